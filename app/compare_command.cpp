// `radiant compare A B`: how far two renders are apart, the tool for checking convergence and
// comparing renderers. Prints RMSE, mean relative error and PSNR; optionally writes a
// false-colour image of the per-pixel difference, and with --surfaces SCENE compares the mean
// of each surface the scene's camera sees (how radiosity is judged against a path tracer).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <utility>

#include "commands.h"
#include "radiant/image/false_colour.h"
#include "output_paths.h"
#include "radiant/image/image_format.h"
#include "radiant/image/image_io.h"
#include "radiant/image/metrics.h"
#include "radiant/import/builtin_scenes.h"
#include "radiant/import/scene_loader.h"
#include "radiant/render/trace/embree_scene.h"
#include "radiant/scene/camera_rays.h"

namespace radiant::app {
namespace {

struct CompareArgs {
  std::string test, reference, difference, surfaces;
};

// Per mesh of `scene`, the mean of each image over the pixels whose whole footprint (centre and
// four corners) the scene's camera sees on that mesh; one line per mesh with 20 pixels or more.
void compare_surfaces(const Scene& scene, const Film& a, const Film& b) {
  const trace::EmbreeScene accel(scene);
  const CameraRays rays(scene.camera, a.width(), a.height());
  std::vector<Rgb> sum_a(scene.meshes.size()), sum_b(scene.meshes.size());
  std::vector<int> count(scene.meshes.size(), 0);
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      int mesh = -1;
      bool same = true;
      for (const Vec2 o : {Vec2(0.5f, 0.5f), Vec2(0.01f, 0.01f), Vec2(0.99f, 0.01f), Vec2(0.01f, 0.99f), Vec2(0.99f, 0.99f)}) {
        const auto h = accel.intersect(rays.ray(float(x) + o.x, float(y) + o.y));
        if (!h || (mesh >= 0 && mesh != int(h->mesh))) same = false;
        if (h && mesh < 0) mesh = int(h->mesh);
      }
      if (!same || mesh < 0) continue;
      sum_a[std::size_t(mesh)] += a.at(x, y);
      sum_b[std::size_t(mesh)] += b.at(x, y);
      ++count[std::size_t(mesh)];
    }
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    if (count[m] < 20) continue;
    const float la = (sum_a[m] / float(count[m])).luminance(), lb = (sum_b[m] / float(count[m])).luminance();
    char ratio[32] = "-";  // no ratio to a black reference
    if (lb > 0) std::snprintf(ratio, sizeof ratio, "%.5f", double(la / lb));
    std::printf("surface %zu \"%s\" pixels %d luminance %.6g %.6g ratio %s\n", m, scene.meshes[m].name.c_str(), count[m], la, lb,
                ratio);
  }
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", "Compare an image with a reference: RMSE, relative error, PSNR");
  cmd->add_option("test", args->test, "Image to judge (.exr, .pfm or .png)")->required();
  cmd->add_option("reference", args->reference, "Reference image")->required();
  cmd->add_option("-d,--difference", args->difference, "Write a false-colour difference image here");
  cmd->add_option("--surfaces", args->surfaces,
                  "Also compare each surface's mean, as the camera of this scene (file or built-in name) sees it");
  return [cmd, args]() -> int {
    if (!*cmd) return -1;
    if (cmd->count("--difference") > 0 && args->difference.empty())
      throw std::invalid_argument("--difference: an empty file name");
    if (!args->difference.empty()) {
      image_format_from_path(args->difference);
      check_output_paths({{args->difference, "--difference"}},
                         {{args->test, "the test image"}, {args->reference, "the reference image"}});
    }
    // The scene first: a bad one fails before anything is printed.
    std::optional<Scene> scene;
    if (!args->surfaces.empty()) {
      scene = builtin_scene(args->surfaces);
      if (!scene) scene = load_scene_file(args->surfaces);
    }
    const Film a = read_image(args->test), b = read_image(args->reference);
    // One NaN makes every metric NaN: say which image holds them instead of printing "rmse nan".
    for (const auto& [film, name] : {std::pair{&a, &args->test}, std::pair{&b, &args->reference}}) {
      std::size_t bad = 0;
      for (const Rgb& p : film->pixels()) bad += !p.is_finite();
      if (bad > 0)
        throw std::invalid_argument(*name + ": " + std::to_string(bad) + (bad == 1 ? " pixel is" : " pixels are") +
                                    " not finite (NaN or infinity); no error metric can be computed");
    }
    if (a.width() != b.width() || a.height() != b.height())
      throw std::invalid_argument(args->test + " is " + std::to_string(a.width()) + "x" + std::to_string(a.height()) +
                                  " but " + args->reference + " is " + std::to_string(b.width()) + "x" +
                                  std::to_string(b.height()));
    std::printf("rmse %.6g\nmean_relative_error %.6g\npsnr %.3f dB\nmean_luminance %.6g %.6g\n", rmse(a, b),
                mean_relative_error(a, b), psnr(a, b), mean_luminance(a), mean_luminance(b));
    if (scene) compare_surfaces(*scene, a, b);
    if (!args->difference.empty()) write_image(false_colour_difference(a, b), args->difference);
    return 0;
  };
}

}  // namespace radiant::app
