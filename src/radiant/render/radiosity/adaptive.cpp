#include "radiant/render/radiosity/adaptive.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include "radiant/math/rng.h"

namespace radiant::radiosity {

std::vector<bool> elements_to_split(const Elements& elements, const std::vector<Rgb>& radiosity,
                                    const RefinementOptions& options) {
  const std::size_t n = elements.size();
  std::vector<bool> split(n, false);
  // The scale differences are judged against: the mean reflected luminance, area-weighted.
  double sum = 0, area = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Element& e = elements.elements[i];
    sum += double((radiosity[i] - e.exitance).luminance()) * e.area;
    area += e.area;
  }
  const double limit = options.threshold * (area > 0 ? sum / area : 0);
  if (!(limit > 0)) return split;

  std::vector<double> jump(n, 0.0);  // each element's largest difference to an edge neighbour
  for (std::size_t m = 0; m < elements.scene.meshes.size(); ++m) {
    const TriangleMesh& mesh = elements.scene.meshes[m];
    std::unordered_map<std::uint64_t, std::uint32_t> first_face;  // edge -> the face seen first
    first_face.reserve(mesh.triangle_count() * 2);
    for (std::uint32_t f = 0; f < mesh.triangle_count(); ++f)
      for (int k = 0; k < 3; ++k) {
        std::uint32_t a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
        if (a > b) std::swap(a, b);
        const auto [it, inserted] = first_face.try_emplace((std::uint64_t(a) << 32) | b, f);
        if (inserted) continue;
        const std::uint32_t i = elements.id(std::uint32_t(m), f), j = elements.id(std::uint32_t(m), it->second);
        const double d = std::abs(double(radiosity[i].luminance()) - double(radiosity[j].luminance()));
        jump[i] = std::max(jump[i], d);
        jump[j] = std::max(jump[j], d);
      }
  }
  std::vector<std::uint32_t> marked;
  for (std::uint32_t i = 0; i < n; ++i)
    if (jump[i] > limit) marked.push_back(i);
  // A split adds three elements (more where the closure splits neighbours or adds green halves).
  const std::size_t room = options.max_elements > n ? (options.max_elements - n) / 3 : 0;
  if (marked.size() > room) {
    std::partial_sort(marked.begin(), marked.begin() + std::ptrdiff_t(room), marked.end(),
                      [&](std::uint32_t a, std::uint32_t b) { return jump[a] > jump[b]; });
    marked.resize(room);
  }
  for (const std::uint32_t i : marked) split[i] = true;
  return split;
}

namespace {

// Identifies a triangle of the derived scene across refinements: its mesh and its corners
// (vertex indices survive refinement; new vertices are appended).
std::uint64_t triangle_key(std::uint32_t mesh, std::array<std::uint32_t, 3> v) {
  std::sort(v.begin(), v.end());
  std::uint64_t h = mix_bits(mesh);
  for (const std::uint32_t i : v) h = mix_bits(h ^ i);
  return h;
}

// What a pass keeps of the solution before it refines: each patch's radiosity, and which
// element each triangle was. Taken before the split, so the old elements need not be copied.
struct Before {
  std::vector<Rgb> patch_radiosity;
  std::unordered_map<std::uint64_t, std::uint32_t> element_of;  // triangle_key -> old element id
};

Before remember(const Elements& el, const Solution& s) {
  Before b;
  b.patch_radiosity.resize(el.patches.size());
  for (std::size_t p = 0; p < el.patches.size(); ++p) {
    const Patch& patch = el.patches[p];
    Rgb sum(0);
    for (std::uint32_t k = patch.first; k < patch.first + patch.count; ++k) sum += s.radiosity[k] * el.elements[k].area;
    b.patch_radiosity[p] = patch.area > 0 ? sum / patch.area : Rgb(0);
  }
  for (std::uint32_t i = 0; i < el.size(); ++i) {
    const Element& e = el.elements[i];
    b.element_of.emplace(triangle_key(e.mesh, el.scene.meshes[e.mesh].triangles[e.face]), i);
  }
  return b;
}

// The solution on the refined elements: unchanged elements keep their values, new ones gather
// from the patches' radiosity.
Solution carry_over(const Before& before, const Solution& old, const Elements& after, const SolveOptions& options) {
  Solution s = old;
  const std::size_t n = after.size();
  s.radiosity.assign(n, Rgb(0));
  s.irradiance.assign(n, Rgb(0));
  s.unshot.assign(n, Rgb(0));
  std::vector<std::uint32_t> receivers;
  for (std::uint32_t j = 0; j < n; ++j) {
    const Element& e = after.elements[j];
    const auto it = before.element_of.find(triangle_key(e.mesh, after.scene.meshes[e.mesh].triangles[e.face]));
    if (it == before.element_of.end()) {
      receivers.push_back(j);
      continue;
    }
    s.radiosity[j] = old.radiosity[it->second];
    s.irradiance[j] = old.irradiance[it->second];
    s.unshot[j] = old.unshot[it->second];
  }
  const auto start = std::chrono::steady_clock::now();
  regather(after, options, before.patch_radiosity, receivers, s);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace

Solution solve_adaptive(Elements& elements, const SolveOptions& solve_options, const RefinementOptions& options) {
  Solution solution = solve(elements, solve_options);
  double seconds = solution.seconds;
  for (int pass = 0; pass < options.passes && !solution.interrupted; ++pass) {
    const std::vector<bool> split = elements_to_split(elements, solution.displayed(elements), options);
    const Before before = options.resolve ? Before{} : remember(elements, solution);
    if (refine_elements(elements, split, options.max_level) == 0) break;
    solution = options.resolve ? solve(elements, solve_options) : carry_over(before, solution, elements, solve_options);
    seconds += solution.seconds;
  }
  solution.seconds = seconds;
  return solution;
}

}  // namespace radiant::radiosity
