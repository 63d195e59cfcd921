// Radiosity on the built-in Cornell box: time (and peak memory) to converge, by element count
// and form-factor method.
//
// Cases: element sizes that mesh the box into about 1k, 4k, 16k and 64k elements; hemicube
// (resolution 128) and ray-cast (8 visibility rays) form factors; progressive shooting.
//   converge/...  solves until the unshot power is below 0.1% of the emitted: the whole cost.
//   shots/...     a fixed 200 shots: the cost of one shot, which grows with the element count
//                 (every shot visits every receiver), for sizes where converging takes too long
//                 here. Converging needs about 4.5 shots per element (2332 -> 10448, 8818 -> 39321),
//                 so n^2 growth: the reason for hierarchical radiosity.
//   patches/...   1k or 4k patches each split twice (16 elements a patch: 16k and 64k elements),
//                 converged: patches shoot, elements receive, so the shots follow the patch
//                 count and each shot costs what the element count makes it.
// Counters: elements, shots, unshot (fraction left), ms_per_shot, and peak_rss_MB (the
// process's high-water mark so far, so read it in case order).
//
// Run: ./radiosity_bench   (single iterations: a converged 4k solve takes minutes)

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <vector>

#include "radiant/render/radiosity/elements.h"
#include "radiant/render/radiosity/solver.h"
#include "radiant/import/builtin_scenes.h"

namespace {

using namespace radiant;
using namespace radiant::radiosity;

const Scene& cornell() {
  static const Scene s = *builtin_scene("cornell");
  return s;
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

void run(benchmark::State& state, float element_size, FormFactorMethod method, std::size_t max_shots,
         int levels = 0) {
  SolveOptions options;
  options.form_factors = method;
  options.max_shots = max_shots;
  if (max_shots > 0) options.convergence = 1e-12;  // stop on the shot count
  Solution solution;
  std::size_t elements = 0;
  for (auto _ : state) {
    Elements el = make_elements(cornell(), {.element_size = element_size, .max_elements = 0});
    for (int level = 0; level < levels; ++level) refine_elements(el, std::vector<bool>(el.size(), true), levels);
    elements = el.size();
    solution = solve(el, options);
  }
  state.counters["elements"] = double(elements);
  state.counters["patches"] = double(make_elements(cornell(), {.element_size = element_size, .max_elements = 0}).patches.size());
  state.counters["shots"] = double(solution.steps);
  state.counters["unshot"] = solution.unshot_fraction;
  state.counters["ms_per_shot"] = solution.steps ? 1e3 * solution.seconds / double(solution.steps) : 0;
  state.counters["peak_rss_MB"] = peak_rss_mb();
}

// Element sizes (scene units, the box is ~556 wide) for about 1k, 4k, 16k and 64k elements.
constexpr float k1k = 98, k4k = 48, k16k = 24, k64k = 12;

void register_all() {
  for (auto [name, method] : {std::pair{"hemicube", FormFactorMethod::kHemicube}, std::pair{"ray", FormFactorMethod::kRayCast}}) {
    for (auto [label, size] : {std::pair{"1k", k1k}, std::pair{"4k", k4k}})
      benchmark::RegisterBenchmark((std::string("converge/") + name + "/" + label).c_str(),
                                   [=](benchmark::State& s) { run(s, size, method, 0); })
          ->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
    for (auto [label, size] : {std::pair{"16k", k16k}, std::pair{"64k", k64k}})
      benchmark::RegisterBenchmark((std::string("shots/") + name + "/" + label).c_str(),
                                   [=](benchmark::State& s) { run(s, size, method, 200); })
          ->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
    for (auto [label, size] : {std::pair{"1k-16k", k1k}, std::pair{"4k-64k", k4k}})
      benchmark::RegisterBenchmark((std::string("patches/") + name + "/" + label).c_str(),
                                   [=](benchmark::State& s) { run(s, size, method, 0, 2); })
          ->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
