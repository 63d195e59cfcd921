// `radiant render --renderer radiosity`: its options and its run (mesh, solve, display).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "option_checks.h"
#include "renderers.h"
#include "radiant/render/radiosity/adaptive.h"
#include "radiant/render/radiosity/display.h"
#include "radiant/render/radiosity/elements.h"
#include "radiant/render/radiosity/hierarchical.h"
#include "radiant/render/radiosity/repeated_triangles.h"
#include "radiant/render/radiosity/solution_file.h"
#include "radiant/render/radiosity/solver.h"

namespace radiant::app {

void add_radiosity_options(CLI::App* r, RadiosityArgs& a) {
  auto* group = "Radiosity";
  r->add_option("--display", a.display,
                "How to show the solution: gouraud (rasterized vertex radiosities), flat (each element "
                "constant: the mesh), gather (ray traced: exact direct light + one-bounce final gather), links "
                "(hierarchical: each element in false colour by the links its light arrives by)")
      ->check(CLI::IsMember({"gouraud", "flat", "gather", "links"}))->capture_default_str()->group(group);
  r->add_option("--element-size", a.element_size, "Longest element edge in scene units (0: the bounding sphere's diameter / 15)")
      ->check(finite_number())->check(CLI::NonNegativeNumber)->capture_default_str()->group(group);
  r->add_option("--max-elements", a.max_elements, "Element budget; the element size grows to keep it")
      ->check(CLI::Range(std::size_t(1), std::size_t(1) << 26))->capture_default_str()->group(group);
  r->add_option("--form-factors", a.form_factors,
                "Progressive and gauss-seidel solvers: hemicube (rasterized; the default) or ray (contour formula, Embree visibility)")
      ->check(CLI::IsMember({"hemicube", "ray"}))->group(group);
  r->add_option("--solver", a.solver,
                "hierarchical (links between quadtree levels, ray-cast form factors; splits each triangle 2^k x 2^k), "
                "progressive (shooting) or gauss-seidel (gathering, stores n^2 form factors); auto: hierarchical, "
                "unless --form-factors or --refine asks for the others")
      ->check(CLI::IsMember({"auto", "hierarchical", "progressive", "gauss-seidel"}))->capture_default_str()->group(group);
  r->add_option("--link-tolerance", a.link_tolerance,
                "Hierarchical: split a link whose estimated error exceeds this fraction of the receiver's irradiance")
      ->check(finite_number())->check(CLI::Range(1e-4, 1.0))->capture_default_str()->group(group);
  r->add_option("--converge", a.convergence, "Stop when the unshot power (hierarchical, gauss-seidel: a sweep's change) is below this fraction of the emitted")
      ->check(finite_number())->check(CLI::Range(1e-9, 1.0))->capture_default_str()->group(group);
  r->add_option("--hemicube-res", a.hemicube_resolution, "Hemicube top face resolution (even)")
      ->check(CLI::Range(2, 4096))->capture_default_str()->group(group);
  r->add_option("--visibility-rays", a.visibility_rays, "Ray-cast form factors: shadow rays per element pair (0: no occlusion)")
      ->check(CLI::Range(0, 1024))->capture_default_str()->group(group);
  r->add_option("--gather-rays", a.gather_rays, "Final-gather rays per camera sample (display gather; --spp sets the samples)")
      ->check(CLI::Range(1, 65536))->capture_default_str()->group(group);
  r->add_option("--refine", a.refine_passes,
                "Adaptive subdivision: solve, split elements where the radiosity jumps, solve again, N times")
      ->check(CLI::Range(0, 16))->capture_default_str()->group(group);
  r->add_option("--refine-threshold", a.refine_threshold,
                "Split across an edge whose luminance jump exceeds this fraction of the mean reflected luminance")
      ->check(finite_number())->check(CLI::Range(1e-6, 1e6))->capture_default_str()->group(group);
  r->add_option("--refine-levels", a.refine_levels, "Most splits of a patch (each halves the element's edges)")
      ->check(CLI::Range(1, 12))->capture_default_str()->group(group);
  r->add_option("--save-solution", a.save_solution, "Save the solution to FILE, to show other views without solving")
      ->group(group);
  r->add_option("--load-solution", a.load_solution, "Show the solution saved in FILE (same scene and meshing) instead of solving")
      ->check(CLI::ExistingFile)->group(group);
}

namespace {

// False colour for the links each element's light arrives by, on a log scale from the fewest
// (dark blue) through green and yellow to the most (red), as radiance pi x colour for the flat
// display (which shows B / pi).
std::vector<Rgb> link_colours(const std::vector<float>& links) {
  float lo = 0, hi = 0;
  bool first = true;
  for (const float v : links)
    if (v > 0) {
      lo = first ? v : std::min(lo, v);
      hi = first ? v : std::max(hi, v);
      first = false;
    }
  const Rgb ramp[] = {{0.05f, 0.05f, 0.35f}, {0.1f, 0.35f, 0.9f}, {0.1f, 0.75f, 0.3f}, {0.95f, 0.85f, 0.1f}, {0.9f, 0.1f, 0.05f}};
  std::vector<Rgb> out(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    const float t = links[i] > 0 && hi > lo ? std::log(links[i] / lo) / std::log(hi / lo) : 0;
    const float x = std::clamp(t, 0.0f, 1.0f) * 4;
    const int k = std::min(3, int(x));
    const Rgb c = ramp[k] * (1 - (x - float(k))) + ramp[k + 1] * (x - float(k));
    out[i] = c * kPi;
  }
  return out;
}

}  // namespace

std::uint64_t radiosity_memory(const Scene& scene, const RenderSettings& settings, const RenderArgs& args) {
  const std::uint64_t pixels = std::uint64_t(settings.width) * std::uint64_t(settings.height);
  const std::uint64_t ss = std::uint64_t(args.raster.supersample);
  // Elements (geometry, radiosities, links into the adaptive mesh: a few hundred bytes each),
  // at most the budget; the display like the rasterizer's.
  // Hierarchical: its links (measured 19 to 99 per element in the Cornell box, up to 400 with
  // clusters of many small triangles; 12 bytes, held twice while sorted), the quadtree and the
  // clusters' tables: 8 kB per element at most (measured 14 kB of peak RSS per element in all,
  // scene and Embree included, for 18,912 elements of 16,256 input triangles).
  // Finer tolerances make more links: 27 kB per element measured at --link-tolerance 1e-4 on
  // scenes/cornell-ball.json, so the allowance grows as (0.01 / tolerance)^0.3 below 0.01.
  const bool hierarchical = args.radiosity.solver == "hierarchical" || args.radiosity.solver == "auto";
  const double finer = std::pow(std::max(1.0, 0.01 / std::max(args.radiosity.link_tolerance, 1e-4)), 0.3);
  const std::uint64_t per_element = hierarchical ? std::uint64_t(8192 * finer) : 512;
  // The hierarchical solver does not refine its elements: the meshing's count is the count
  // (the classic solvers' --refine may grow to the budget). An error in planning (too many
  // triangles) is said by the render itself.
  std::uint64_t elements = args.radiosity.max_elements;
  if (hierarchical && args.radiosity.refine_passes == 0) try {
      elements = std::min<std::uint64_t>(
          elements, radiosity::planned_element_count(
                        scene, {.element_size = args.radiosity.element_size, .max_elements = args.radiosity.max_elements, .power_of_two = true}));
    } catch (const std::exception&) {
    }
  return elements * per_element + pixels * ss * ss * (16 + sizeof(Rgb)) + 3 * pixels * sizeof(Rgb);
}

Rendered render_radiosity(const Scene& scene, const RenderSettings& settings, const RenderArgs& all_args,
                          const RenderOptions& common) {
  const RadiosityArgs& args = all_args.radiosity;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  // auto: hierarchical, unless the classic solvers' options ask for them. Loading, those
  // options are ignored (and said so): auto is then hierarchical, as for the solve that saved it.
  std::string solver = args.solver;
  if (solver == "auto") {
    const bool classic = args.load_solution.empty() && (!args.form_factors.empty() || args.refine_passes > 0);
    solver = classic ? "progressive" : "hierarchical";
  }
  const bool hierarchical = solver == "hierarchical";
  if (args.display == "links" && (!hierarchical || !args.load_solution.empty()))
    throw std::invalid_argument("--display links shows the links of a hierarchical solve: give --solver hierarchical (without "
                                "--load-solution)");
  if (hierarchical && args.refine_passes > 0)
    throw std::invalid_argument("--refine is for the progressive and gauss-seidel solvers: the hierarchical solver refines its links");
  // Exact repeats of a triangle would each send and receive as if alone (repeated_triangles.h).
  Scene unrepeated = scene;
  if (const std::size_t repeats = radiosity::drop_repeated_triangles(unrepeated); repeats > 0)
    std::cerr << "radiant: warning: " << repeats << " triangle" << (repeats == 1 ? " repeats" : "s repeat")
              << " another exactly (the same corners and facing): radiosity leaves the repeats out\n";
  radiosity::Elements elements = radiosity::make_elements(
      unrepeated, {.element_size = args.element_size, .max_elements = args.max_elements, .power_of_two = hierarchical});
  for (const auto& m : elements.non_diffuse_materials)
    std::cerr << "radiant: warning: radiosity treats material '" << m
              << "' as diffuse with its albedo at normal incidence (the gather display still traces mirrors and glass)\n";
  for (int l : elements.unsupported_lights)
    std::cerr << "radiant: warning: light " << l << " is not an area light: the radiosity solution ignores it"
              << (args.display == "gather" ? " (the gather display lights directly with it)\n" : "\n");
  for (int l : elements.two_sided_emitters)
    std::cerr << "radiant: warning: light " << l << " is two-sided: radiosity shoots from its front face only\n";

  radiosity::SolveOptions options;
  const std::string form_factors = args.form_factors.empty() ? "hemicube" : args.form_factors;
  options.form_factors = form_factors == "ray" ? radiosity::FormFactorMethod::kRayCast : radiosity::FormFactorMethod::kHemicube;
  options.solver = hierarchical                   ? radiosity::SolverKind::kHierarchical
                   : solver == "gauss-seidel" ? radiosity::SolverKind::kGaussSeidel
                                                   : radiosity::SolverKind::kProgressive;
  options.link_tolerance = args.link_tolerance;
  if (args.hemicube_resolution % 2 != 0) throw std::invalid_argument("--hemicube-res must be even");
  options.hemicube_resolution = args.hemicube_resolution;
  options.visibility_rays = args.visibility_rays;
  options.convergence = args.convergence;
  static_cast<WorkOptions&>(options) = common;
  radiosity::Solution solution;
  if (!args.load_solution.empty()) {
    solution = radiosity::load_solution(args.load_solution, elements);
    if (solution.interrupted)
      std::cerr << "radiant: warning: " << args.load_solution << ": the solve that made this solution was interrupted after "
                << solution.steps << " steps (unshot " << solution.unshot_fraction << "): the light is not yet all distributed\n";
  } else {
    solution = radiosity::solve_adaptive(
        elements, options,
        {.passes = args.refine_passes, .threshold = args.refine_threshold, .max_level = args.refine_levels,
         .max_elements = args.max_elements});
  }
  // A solve that diverged (it should not: a bug, or geometry no solver here handles) is an
  // error, not an image of black pixels.
  for (const Rgb& b : solution.radiosity)
    if (!b.is_finite())
      throw std::runtime_error("radiosity: the solution diverged (a radiosity is not finite); try --solver progressive");
  std::vector<std::string> failed;
  if (!args.save_solution.empty()) {
    // A solution that cannot be saved must not cost the image: it is reported at the end.
    try {
      radiosity::save_solution(args.save_solution, elements, solution);
      if (solution.interrupted)
        std::cerr << "radiant: warning: " << args.save_solution << ": saved the interrupted solve, marked as such\n";
    } catch (const std::exception& e) {
      failed.push_back(std::string("--save-solution: ") + e.what());
    }
  }
  const auto t1 = Clock::now();

  radiosity::DisplayOptions display;
  static_cast<RenderOptions&>(display) = common;
  display.supersample = all_args.raster.supersample;
  display.spp = settings.spp;
  display.gather_rays = args.gather_rays;
  display.max_depth = settings.max_depth;
  const radiosity::DisplayMode mode = args.display == "gather" ? radiosity::DisplayMode::kGather
                                      : args.display == "flat" ? radiosity::DisplayMode::kFlat
                                                               : radiosity::DisplayMode::kGouraud;
  Film film = args.display == "links"
                  ? radiosity::render_elements(elements, link_colours(solution.links_through), radiosity::DisplayMode::kFlat, display)
                  : radiosity::render(elements, solution, mode, display);
  const auto t2 = Clock::now();

  char buf[320];
  std::snprintf(buf, sizeof buf,
                "radiosity (%s form factors, %s, %zu patches of size %.3g, %zu elements, %zu %s, unshot %.2g%s; solve %.2f s) "
                "shown %s%s in %.2f s",
                hierarchical ? "ray-cast" : form_factors.c_str(), solver.c_str(), elements.patches.size(), double(elements.element_size), elements.size(),
                solution.steps, options.solver == radiosity::SolverKind::kProgressive ? "shots"
                                : hierarchical ? ("sweeps over " + std::to_string(solution.links) + " links").c_str()
                                               : "sweeps",
                solution.unshot_fraction, solution.interrupted ? ", interrupted" : "",
                std::chrono::duration<double>(t1 - t0).count(), args.display.c_str(),
                mode == radiosity::DisplayMode::kGather ? (", " + std::to_string(settings.spp) + " spp x " +
                                                           std::to_string(args.gather_rays) + " gather rays").c_str()
                                                        : "",
                std::chrono::duration<double>(t2 - t1).count());
  std::string what = buf;
  if (!args.load_solution.empty()) what = "solution from " + args.load_solution + ", " + what;
  return {std::move(film), what, failed};
}

}  // namespace radiant::app
