#pragma once
// The scan-line renderer: project, clip, rasterize with a depth buffer, then shade each
// visible pixel flat (one shade per triangle), Gouraud (shade vertices, interpolate colour)
// or Phong (interpolate normals, renormalise, shade per pixel).

#include "radiant/image/film.h"
#include "radiant/render/render_options.h"
#include "radiant/scene/scene.h"

namespace radiant::raster {

struct RasterOptions : RenderOptions {
  ShadingMode shading = ShadingMode::kPhong;
  Rgb ambient{0};
  // Anti-aliasing: supersample^2 visibility samples per pixel on a regular grid, averaged (a
  // box filter). 1 shades each pixel centre once.
  int supersample = 1;
  // With supersample > 1: false shades each triangle a pixel's samples see once, at the mean of
  // those samples, weighted by their count (multisampling, as GPUs' MSAA: edges anti-aliased
  // at the cost of one shade per pixel inside a triangle); true shades every sample
  // (supersampling: also smooths highlights and shadow edges within a triangle). The mean of a
  // triangle's samples may lie where another triangle covers it (the caveat of GPUs' centroid
  // sampling too); above 8 x 8 samples every sample is shaded.
  bool sample_shading = false;
  // How many point (or distant) sources stand for each light with extent: area lights as N
  // cosine point sources of equal power on a stratified grid (N x N cells on a quad when N is
  // a square), line lights as N points, skies as N distant sources. 1: one point per emitter.
  int light_samples = 16;
  // Shadows from depth maps drawn from every delta source (shadow_maps.h); off here, so the
  // library's callers choose, on in the command line.
  bool shadows = false;
  int shadow_map_resolution = 512;  // texels along a map's side
};

// Options as the scene's render settings ask for them.
RasterOptions options_from(const RenderSettings& settings);

Film render(const Scene& scene, const RasterOptions& options);

}  // namespace radiant::raster
