#include "radiant/render/radiosity/hierarchical.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "radiant/math/rng.h"
#include "radiant/render/radiosity/form_factors.h"
#include "radiant/render/radiosity/clusters.h"
#include "radiant/render/radiosity/hierarchy.h"
#include "radiant/render/radiosity/linking.h"
#include "radiant/render/raster/closed_mesh.h"
#include "radiant/render/trace/surface.h"
#include "radiant/util/interrupt.h"
#include "radiant/util/progress_bar.h"

namespace radiant::radiosity {
namespace {

constexpr int kMaxPasses = 4;

// Push-pull below `id`: its irradiance is what arrives from above plus its own links'; a leaf
// turns it into radiosity, a parent averages its children's (radiosity and irradiance) by
// their exposed areas (what a source of that radiosity emits from). Returns the node's
// radiosity.
Rgb push_pull(const Hierarchy& h, const std::vector<float>& exposed, std::uint32_t id, Rgb from_above,
              const std::vector<Rgb>& gathered, std::vector<Rgb>& b, std::vector<Rgb>& irradiance) {
  const HierarchyNode& node = h.nodes[id];
  const Rgb total = from_above + gathered[id];
  if (node.leaf()) {
    irradiance[id] = total;
    return b[id] = node.exitance + node.reflectance * total;
  }
  Rgb sum(0), irr(0);
  for (std::uint32_t c = node.first_child; c < node.first_child + 4; ++c) {
    sum += push_pull(h, exposed, c, total, gathered, b, irradiance) * exposed[c];
    irr += irradiance[c] * exposed[c];
  }
  const float weight = exposed[id];
  irradiance[id] = weight > 0 ? irr / weight : total;
  return b[id] = weight > 0 ? sum / weight : node.exitance + node.reflectance * total;
}

// Each node's area that is not inside a closed object (the floor under a block): for a leaf,
// its area times the fraction of points on it (a stratified few) whose normal ray first meets
// the back of a face; for a parent, its children's sum.
std::vector<float> exposed_areas(const Hierarchy& h, const trace::EmbreeScene& accel, const Scene& scene,
                                 const std::vector<bool>& closed, std::uint64_t seed) {
  constexpr int kPoints = 8;
  std::vector<float> exposed(h.nodes.size(), 0.0f);
  tbb::parallel_for(std::size_t(0), h.nodes.size(), [&](std::size_t i) {
    const HierarchyNode& node = h.nodes[i];
    if (!node.leaf()) return;
    Rng rng(mix_bits(seed ^ i), 5);
    int open = 0;
    for (int k = 0; k < kPoints; ++k) {
      const Vec3 p = sample_triangle(node.corners, {(float(k) + rng.next_float()) / float(kPoints), rng.next_float()});
      if (!starts_inside_closed_mesh(accel, scene, closed, trace::spawn_ray(p, node.normal, node.normal))) ++open;
    }
    exposed[i] = node.area * float(open) / float(kPoints);
  });
  // Parents after their children: children always come after their parent in `nodes`.
  for (std::size_t i = h.nodes.size(); i-- > 0;) {
    const HierarchyNode& node = h.nodes[i];
    if (node.leaf()) continue;
    float sum = 0;
    for (std::uint32_t c = node.first_child; c < node.first_child + 4; ++c) sum += exposed[c];
    exposed[i] = sum;
  }
  return exposed;
}

// Each cluster's radiosity, the exposed-area-weighted mean of its children's: b holds the
// nodes' and then the clusters' (children come after their parent, so backwards).
void pull_clusters(const Hierarchy& h, const Clusters& clusters, const std::vector<float>& exposed, std::vector<Rgb>& b) {
  const std::size_t base = h.nodes.size();
  for (std::size_t c = clusters.nodes.size(); c-- > 0;) {
    const Cluster& cn = clusters.nodes[c];
    Rgb sum(0);
    for (const std::uint32_t child : cn.children) {
      if (child & Cluster::kRootBit) {
        const std::uint32_t root = child & ~Cluster::kRootBit;
        sum += b[root] * exposed[root];
      } else {
        sum += b[base + child] * clusters.nodes[child].area;
      }
    }
    b[base + c] = cn.area > 0 ? sum / cn.area : Rgb(0);
  }
}

double channel_sum(Rgb c) { return double(c.r) + double(c.g) + double(c.b); }

// The first leaf below node `id` (its element tells the node's mesh).
std::uint32_t first_leaf(const Hierarchy& h, std::uint32_t id) {
  while (!h.nodes[id].leaf()) id = h.nodes[id].first_child;
  return h.nodes[id].element;
}

// Jacobi sweeps of gather and push-pull until the change of power in a sweep is below the
// convergence threshold; b is the start and the result. Returns the sweeps made.
std::size_t iterate(const Hierarchy& h, const Clusters& clusters, const std::vector<float>& exposed, const Links& links, double emitted,
                    const SolveOptions& options, std::vector<Rgb>& b, std::vector<Rgb>& irradiance, ProgressBar& bar,
                    Solution& s) {
  std::vector<Rgb> gathered(h.nodes.size()), next(b.size());
  std::size_t sweeps = 0;
  for (; sweeps < std::size_t(options.max_sweeps); ++sweeps) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, h.nodes.size(), 256), [&](const auto& range) {
      for (std::size_t r = range.begin(); r < range.end(); ++r) {
        Rgb sum(0);
        for (std::uint32_t k = links.begin[r]; k < links.begin[r + 1]; ++k) sum += b[links.links[k].source] * links.links[k].factor;
        gathered[r] = sum;
      }
    });
    tbb::parallel_for(std::size_t(0), h.root_count,
                      [&](std::size_t r) { push_pull(h, exposed, std::uint32_t(r), Rgb(0), gathered, next, irradiance); });
    pull_clusters(h, clusters, exposed, next);
    double change = 0;
    for (std::size_t i = 0; i < h.nodes.size(); ++i)
      if (h.nodes[i].leaf()) {
        const Rgb d = next[i] - b[i];
        change += exposed[i] * (std::abs(d.r) + std::abs(d.g) + std::abs(d.b));
      }
    b.swap(next);
    s.unshot_fraction = emitted > 0 ? change / emitted : 0;
    if (options.convergence < 1)
      bar.update(std::min(1.0, std::log(std::max(s.unshot_fraction, 1e-12)) / std::log(options.convergence)));
    if (s.unshot_fraction < options.convergence) return sweeps + 1;
    if (interrupt_requested()) {
      s.interrupted = true;
      return sweeps + 1;
    }
  }
  return sweeps;
}

// Per mesh: whether its source triangles (the roots) close a volume, every edge met by exactly
// one other triangle running it the other way (by the corners' exact positions, so that a
// box whose faces do not share vertex indices still closes). Only the back of a closed mesh's
// faces has an inside behind it; an open one-sided panel's back is just its underside.
std::vector<bool> closed_meshes(const Hierarchy& h, std::size_t mesh_count, const Elements& elements) {
  std::vector<TriangleMesh> sources(mesh_count);  // each mesh's input triangles, from its roots
  for (std::size_t r = 0; r < h.root_count; ++r) {
    TriangleMesh& m = sources[elements.elements[first_leaf(h, std::uint32_t(r))].mesh];
    const auto first = std::uint32_t(m.positions.size());
    for (const Vec3& c : h.nodes[r].corners) m.positions.push_back(c);
    m.triangles.push_back({first, first + 1, first + 2});
  }
  std::vector<bool> closed(mesh_count, false);
  for (std::size_t m = 0; m < mesh_count; ++m) closed[m] = raster::closed_surface_parts(sources[m], raster::Weld::kExact).has_value();
  return closed;
}

}  // namespace

Solution solve_hierarchical(const Elements& elements, const SolveOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Hierarchy h = build_hierarchy(elements);
  Solution s;
  const std::size_t n = elements.size();
  s.radiosity.assign(n, Rgb(0));
  s.irradiance.assign(n, Rgb(0));
  s.unshot.assign(n, Rgb(0));
  Rgb emitted(0), reflectance_sum(0);
  double area = 0;
  for (const Element& e : elements.elements) {
    emitted += e.exitance * e.area;
    reflectance_sum += e.reflectance * e.area;
    area += e.area;
  }
  s.emitted_power = channel_sum(emitted);
  for (std::size_t i = 0; i < n; ++i) s.radiosity[i] = elements.elements[i].exitance;
  s.links_through.assign(n, 0.0f);
  if (!(s.emitted_power > 0) || n == 0 || !(area > 0)) return s;

  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    const trace::EmbreeScene accel(elements.scene);
    const std::vector<bool> closed = closed_meshes(h, elements.scene.meshes.size(), elements);
    const std::vector<float> exposed = exposed_areas(h, accel, elements.scene, closed, options.seed);
    const Clusters clusters = build_clusters(h, exposed);
    const LinkingScene linking{h, clusters, accel, elements.scene, closed, exposed};
    // The first linking's guess: every node reflects the radiosity of a uniform, closed room
    // of the scene's area and mean reflectance, B = rho E_total / (A (1 - rho_mean)).
    const Rgb rho_mean = reflectance_sum / float(area);
    const Rgb e = emitted / float(area);
    const Rgb reflected(e.r / std::max(0.05f, 1 - rho_mean.r), e.g / std::max(0.05f, 1 - rho_mean.g),
                        e.b / std::max(0.05f, 1 - rho_mean.b));
    std::vector<Rgb> b(h.nodes.size() + clusters.nodes.size()), irradiance(h.nodes.size(), reflected);
    for (std::size_t i = 0; i < h.nodes.size(); ++i) b[i] = h.nodes[i].exitance + h.nodes[i].reflectance * reflected;
    pull_clusters(h, clusters, exposed, b);
    ProgressBar bar("radiosity", 1.0, options.progress);
    // The first linking, from the guess, is 10 times coarser: it need only get B roughly
    // right for the oracle. Then link again from each solution until the links settle.
    std::size_t previous = 0;
    std::vector<float> own(h.nodes.size(), 0.0f);  // links per receiver node, of the last linking
    for (int pass = 0; pass < kMaxPasses && !s.interrupted; ++pass) {
      // Receivers darker than a thousandth of the mean irradiance are held to that much.
      double mean = 0;
      for (std::size_t r = 0; r < h.root_count; ++r) mean += double(irradiance[r].luminance()) * h.nodes[r].area;
      const double tolerance = options.link_tolerance * (pass == 0 ? 10 : 1);
      bool interrupted = false;
      const Links links = link_all(linking, b, irradiance, tolerance, 1e-3 * mean / area, options, interrupted);
      if (interrupted) {
        s.interrupted = true;
        break;
      }
      s.links = links.links.size();
      for (std::size_t i = 0; i < h.nodes.size(); ++i) own[i] = float(links.begin[i + 1] - links.begin[i]);
      s.steps += iterate(h, clusters, exposed, links, s.emitted_power, options, b, irradiance, bar, s);
      const double change = std::abs(double(s.links) - double(previous)) / double(std::max<std::size_t>(1, s.links));
      if (pass > 1 && change < 0.02) break;
      previous = s.links;
    }
    bar.finish();
    // Each node's count plus its ancestors': children come after their parent.
    for (std::size_t i = 0; i < h.nodes.size(); ++i)
      if (!h.nodes[i].leaf())
        for (std::uint32_t c = h.nodes[i].first_child; c < h.nodes[i].first_child + 4; ++c) own[c] += own[i];
    for (std::size_t i = 0; i < h.nodes.size(); ++i)
      if (h.nodes[i].leaf()) {
        s.radiosity[h.nodes[i].element] = b[i];
        s.irradiance[h.nodes[i].element] = irradiance[i];
        s.links_through[h.nodes[i].element] = own[i];
      }
  });
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace radiant::radiosity
