#pragma once
// Radiosity solvers: B_i = E_i + rho_i sum_j F_ij B_j, in RGB, per element.
//
//  * progressive refinement (Cohen et al. 1988): the patch with the most unshot power
//    (sum of A_i dB_i over its elements) shoots it to every element of the other patches,
//    dB_j += rho_j dB_p F_jp, until the unshot
//    power is below `convergence` times the emitted power. Displayed values add the ambient
//    term rho_j * R * sum_k A_k dB_k / A, R = 1 / (1 - mean rho), which stands for what is
//    still unshot. Receivers are processed in parallel (oneTBB).
//  * hierarchical radiosity (hierarchical.h): links between the nodes of quadtrees over the
//    elements, gathered and pushed down until the change in a sweep is below `convergence`
//    times the emitted power. Needs an element mesh of power-of-two splits.
//  * Gauss-Seidel gathering: all form factors first (an n x n matrix, rows in parallel), then
//    sweeps B_i = E_i + rho_i sum_j F_ij B_j until the change in a sweep is below
//    `convergence` times the emitted power.
//
// With hemicube form factors a shooting patch computes its row F_pj and receivers get
// F_jp = F_pj A_p / A_j (reciprocity), which conserves the shot power exactly; with ray-cast
// form factors each receiver computes F_jp from its centroid directly.

#include <cstdint>
#include <functional>
#include <vector>

#include "radiant/render/radiosity/elements.h"
#include "radiant/render/render_options.h"

namespace radiant::radiosity {

enum class FormFactorMethod { kHemicube, kRayCast };
enum class SolverKind { kProgressive, kGaussSeidel, kHierarchical };

struct SolveOptions : WorkOptions {
  FormFactorMethod form_factors = FormFactorMethod::kHemicube;
  SolverKind solver = SolverKind::kProgressive;
  int hemicube_resolution = 128;
  int visibility_rays = 8;        // ray cast: shadow rays per element pair
  double convergence = 1e-3;      // unshot (or per-sweep change) / emitted power
  std::size_t max_shots = 0;      // progressive; 0: 50 x patches
  int max_sweeps = 200;           // Gauss-Seidel
  std::size_t max_matrix_elements = 8192;  // Gauss-Seidel stores n^2 floats
  // Hierarchical (hierarchical.h): link where the estimated error of a link's irradiance is
  // below this fraction of the receiver's irradiance; at most max_links links.
  double link_tolerance = 0.01;
  std::size_t max_links = std::size_t(1) << 26;
  // Link through clusters of source triangles (clusters.h); false pairs every two of them at
  // the top instead (n^2 in their number: for checking the clusters against).
  bool clusters = true;
};

struct Solution {
  std::vector<Rgb> radiosity;   // B per element (W m^-2), without the ambient term
  std::vector<Rgb> irradiance;  // H per element: B = E + rho H
  std::vector<Rgb> unshot;      // progressive: what each element has not shot yet
  Rgb ambient{0};               // progressive: the ambient radiosity for display
  std::size_t steps = 0;        // shots or sweeps
  std::size_t links = 0;        // hierarchical: the links of the last linking
  // Hierarchical: per element, the links its light arrives by (its own and its ancestors').
  std::vector<float> links_through;
  double unshot_fraction = 0;   // progressive: unshot / emitted power; GS: last sweep's change
  double emitted_power = 0;     // sum of A E over the channels
  double seconds = 0;
  bool interrupted = false;

  // B + rho * ambient: what the display shows.
  std::vector<Rgb> displayed(const Elements& elements) const;
};

Solution solve(const Elements& elements, const SolveOptions& options);

// Gathering for refined elements (Cohen et al. 1986): each receiver's irradiance becomes
// sum_p F_jp B_p over the patches (B_p with whatever ambient term the caller put in), through
// the receiver's own form factors. The receivers' radiosity
// follows (E + rho H); their unshot power is zero. What they now reflect differently is not
// propagated further: a second-order change, which is what makes this cheaper than a solve.
void regather(const Elements& elements, const SolveOptions& options, const std::vector<Rgb>& patch_radiosity,
              const std::vector<std::uint32_t>& receivers, Solution& solution);

// Power absorbed by the elements, sum of A (1 - rho) H, per channel.
Rgb absorbed_power(const Elements& elements, const Solution& solution);
Rgb emitted_power(const Elements& elements);

}  // namespace radiant::radiosity
