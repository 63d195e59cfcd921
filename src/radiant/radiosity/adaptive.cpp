#include "radiant/radiosity/adaptive.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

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

Solution solve_adaptive(Elements& elements, const SolveOptions& solve_options, const RefinementOptions& options) {
  Solution solution = solve(elements, solve_options);
  double seconds = solution.seconds;
  for (int pass = 0; pass < options.passes && !solution.interrupted; ++pass) {
    const std::vector<bool> split = elements_to_split(elements, solution.displayed(elements), options);
    if (refine_elements(elements, split, options.max_level) == 0) break;
    solution = solve(elements, solve_options);
    seconds += solution.seconds;
  }
  solution.seconds = seconds;
  return solution;
}

}  // namespace radiant::radiosity
