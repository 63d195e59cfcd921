// `radiant render --renderer raster`: its options and its run.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "renderers.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/raster/shadow_maps.h"

namespace radiant::app {

void add_raster_options(CLI::App* r, RasterArgs& a) {
  auto* group = "Rasterizer";
  r->add_option("--supersample", a.supersample, "Anti-aliasing: N x N samples per pixel (1 to 8)")
      ->check(CLI::Range(1, 8))->capture_default_str()->group(group);
  r->add_option("--sample-shading", a.sample_shading,
                "With --supersample: shade every sample (on) or once per pixel and triangle (off: multisampling)")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str()->group(group);
  r->add_option("--shadows", a.shadows, "Rasterizer shadows from depth maps drawn from every light: on or off")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str()->group(group);
  r->add_option("--shadow-map-res", a.shadow_map_resolution, "Texels along each side of a shadow map (16 to 8192)")
      ->check(CLI::Range(16, 8192))->capture_default_str()->group(group);
  r->add_option("--light-samples", a.light_samples,
                "Point sources standing in for each area, line or sky light (rasterizer and whitted)")
      ->check(CLI::Range(1, 4096))->capture_default_str()->group(group);
}

std::uint64_t raster_memory(const Scene& scene, const RenderSettings& settings, const RenderArgs& args) {
  const std::uint64_t pixels = std::uint64_t(settings.width) * std::uint64_t(settings.height);
  const std::uint64_t ss = std::uint64_t(args.raster.supersample);
  // Per supersample: the visibility buffer (1/w, triangle id, two weights) and the fine film.
  const std::uint64_t samples = pixels * ss * ss * (4 + 4 + 8 + sizeof(Rgb));
  const std::uint64_t shadows =
      args.raster.shadows == "on"
          ? raster::ShadowMaps::bytes_needed(delta_lights_of(scene.lights, args.raster.light_samples),
                                             args.raster.shadow_map_resolution)
          : 0;
  return samples + shadows + 3 * pixels * sizeof(Rgb);  // the film, its exposed copy, the encoding
}

Rendered render_raster(const Scene& scene, const RenderSettings& settings, const RenderArgs& args,
                       const RenderOptions& common) {
  if (std::int64_t(std::max(settings.width, settings.height)) * args.raster.supersample > 4 * kMaxImageSide)
    throw std::invalid_argument("--supersample: the image times the supersampling factor is too large");
  raster::RasterOptions options = raster::options_from(settings);
  static_cast<RenderOptions&>(options) = common;
  options.supersample = args.raster.supersample;
  options.sample_shading = args.raster.sample_shading == "on";
  options.light_samples = args.raster.light_samples;
  options.shadows = args.raster.shadows == "on";
  options.shadow_map_resolution = args.raster.shadow_map_resolution;
  return {raster::render(scene, options), std::string("raster, ") + shading_mode_name(settings.shading) + " shading" +
                                              (options.shadows ? ", shadow maps" : "")};
}

}  // namespace radiant::app
