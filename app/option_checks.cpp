#include "option_checks.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace radiant::app {

const CLI::Validator& finite_number() {
  static const CLI::Validator v(
      [](std::string& text) -> std::string {
        std::size_t end = 0;
        double value = 0;
        try {
          value = std::stod(text, &end);
        } catch (const std::exception&) {
          return "not a number: '" + text + "'";
        }
        if (end != text.size()) return "not a number: '" + text + "'";
        return std::isfinite(value) ? "" : "must be a finite number, got '" + text + "'";
      },
      "FINITE");
  return v;
}

const CLI::Validator& uint64_number() {
  static const CLI::Validator v(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error == std::errc::result_out_of_range) return "must be at most 18446744073709551615, got '" + text + "'";
        if (error != std::errc() || end != text.data() + text.size()) return "not a whole number >= 0: '" + text + "'";
        return "";
      },
      "UINT64");
  return v;
}

namespace {

using Names = std::vector<std::string_view>;

struct OptionUse {
  const char* option;
  Names renderers;
  bool names_a_file;  // asking for a file and getting none is an error, not a warning
};

bool among(const std::string& renderer, const Names& names) {
  for (std::string_view n : names)
    if (renderer == n) return true;
  return false;
}

}  // namespace

void check_renderer_options(const std::string& renderer, const std::function<bool(const std::string&)>& given) {
  const Names kTrace = {"whitted", "direct", "path"};
  const Names trace_and_radiosity = {"whitted", "direct", "path", "radiosity"};
  const Names raster_and_radiosity = {"raster", "radiosity"};
  const Names raster_and_whitted = {"raster", "whitted"};
  const Names raster = {"raster"};
  const Names radiosity = {"radiosity"};
  const OptionUse uses[] = {
      {"--checkpoint", kTrace, true},        {"--resume", kTrace, true},
      {"--checkpoint-interval", kTrace, false}, {"--time", kTrace, false},
      {"--filter", kTrace, false},           {"--sampler", kTrace, false},
      {"--spp", trace_and_radiosity, false}, {"--max-depth", trace_and_radiosity, false},
      {"--seed", trace_and_radiosity, false}, {"--shading", raster, false},
      {"--shadows", raster, false},          {"--shadow-map-res", raster, false},
      {"--sample-shading", raster, false},
      {"--supersample", raster_and_radiosity, false}, {"--light-samples", raster_and_whitted, false},
      {"--ambient", raster_and_whitted, false}, {"--save-solution", radiosity, true},
      {"--load-solution", radiosity, true},  {"--display", radiosity, false},
      {"--element-size", radiosity, false},  {"--max-elements", radiosity, false},
      {"--form-factors", radiosity, false},  {"--solver", radiosity, false},
      {"--converge", radiosity, false},      {"--hemicube-res", radiosity, false},
      {"--visibility-rays", radiosity, false}, {"--gather-rays", radiosity, false},
      {"--refine", radiosity, false},        {"--refine-threshold", radiosity, false},
      {"--refine-levels", radiosity, false}, {"--link-tolerance", radiosity, false},
  };
  for (const OptionUse& use : uses) {
    if (!given(use.option) || among(renderer, use.renderers)) continue;
    const std::string what = std::string(use.option) + " does nothing with --renderer " + renderer;
    if (use.names_a_file) throw std::invalid_argument(what);
    std::cerr << "radiant: warning: " << what << " (ignored)\n";
  }
}

namespace {
// A warning for each of `options` the command line gives: it does nothing `because`.
void warn_if_given(const std::function<bool(const std::string&)>& given, std::initializer_list<const char*> options,
                   const std::string& because) {
  for (const char* option : options)
    if (given(option)) std::cerr << "radiant: warning: " << option << " does nothing " << because << " (ignored)\n";
}
}  // namespace

void check_option_pairs(const RenderArgs& args, const std::function<bool(const std::string&)>& given) {
  // Only where the renderer takes the option at all (check_renderer_options says the rest).
  const bool traces = args.renderer == "whitted" || args.renderer == "direct" || args.renderer == "path";
  if (traces && args.trace.checkpoint.empty()) warn_if_given(given, {"--checkpoint-interval"}, "without --checkpoint");
  if (args.renderer == "raster" && args.raster.shadows == "off")
    warn_if_given(given, {"--shadow-map-res"}, "with --shadows off");
  if (args.renderer == "raster" && args.raster.supersample == 1 && args.raster.sample_shading == "on")
    warn_if_given(given, {"--sample-shading"}, "with --supersample 1");
  if (args.renderer != "radiosity") return;
  const std::string& solver = args.radiosity.solver;
  const std::string& form_factors = args.radiosity.form_factors;
  const bool classic = solver == "progressive" || solver == "gauss-seidel";
  if (solver == "hierarchical")
    warn_if_given(given, {"--form-factors", "--hemicube-res"}, "with --solver hierarchical (its links are ray cast)");
  else if (form_factors == "hemicube" || (form_factors.empty() && classic))
    warn_if_given(given, {"--visibility-rays"}, "with --form-factors hemicube");
  else if (form_factors == "ray")
    warn_if_given(given, {"--hemicube-res"}, "with --form-factors ray");
  if (solver != "hierarchical" && (classic || !form_factors.empty() || args.radiosity.refine_passes > 0))
    warn_if_given(given, {"--link-tolerance"}, "without --solver hierarchical");
  if (args.radiosity.refine_passes == 0) warn_if_given(given, {"--refine-threshold", "--refine-levels"}, "without --refine N");
}

void check_radiosity_options(const std::string& display, const std::string& solver, bool loading,
                             const std::function<bool(const std::string&)>& given) {
  auto warn_if_given = [&](std::initializer_list<const char*> options, const std::string& because) {
    app::warn_if_given(given, options, because);
  };
  if (display == "gather")
    warn_if_given({"--supersample"}, "with --display gather (it takes --spp samples per pixel)");
  else
    // The hierarchical solve casts visibility rays too: --seed counts there.
    warn_if_given((solver == "hierarchical" || solver == "auto") && !loading ? std::initializer_list<const char*>{"--spp", "--max-depth", "--gather-rays"}
                                                       : std::initializer_list<const char*>{"--spp", "--seed", "--max-depth", "--gather-rays"},
                  "with --display " + display + " (only gather traces rays)");
  if (!loading) return;
  warn_if_given({"--form-factors", "--converge", "--hemicube-res", "--visibility-rays", "--refine", "--refine-threshold",
                 "--refine-levels", "--link-tolerance"},
                "with --load-solution (the solution is not solved again)");
  // --solver still counts: hierarchical meshes 2^k x 2^k, the others n x n, as the saved
  // solution was (auto picks by the scene alone when loading).
}

}  // namespace radiant::app
