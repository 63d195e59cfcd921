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
#include "radiant/render/radiosity/hierarchy.h"
#include "radiant/render/raster/closed_mesh.h"
#include "radiant/render/trace/surface.h"
#include "radiant/util/interrupt.h"
#include "radiant/util/progress_bar.h"

namespace radiant::radiosity {
namespace {

// Light from `source` to `receiver`: form factor (from the receiver) times visibility.
struct Link {
  std::uint32_t receiver, source;
  float factor;
};

constexpr int kMaxPasses = 4;

Vec3 sample_triangle(const std::array<Vec3, 3>& t, Vec2 u) {
  const float s = std::sqrt(u.x);
  const float b0 = 1 - s, b1 = u.y * s;
  return t[0] * b0 + t[1] * b1 + t[2] * (1 - b0 - b1);
}

// The unoccluded form factor from the point p (normal n) to node s; 0 behind s.
double factor_at(Vec3 p, Vec3 n, const HierarchyNode& s) {
  if (dot(s.normal, p - s.centroid) <= 0) return 0;
  return point_to_polygon(p, n, s.corners);
}

// Whether the first thing `ray` meets is the back of a face of a closed mesh (closed_meshes):
// its origin is then inside a closed object (the floor under a block), a point no light
// reaches from anywhere, not one in shadow. Without closed meshes, no ray is traced.
bool starts_inside_closed_mesh(const trace::EmbreeScene& accel, const Scene& scene, const std::vector<bool>& closed,
                               const Ray& ray) {
  if (std::find(closed.begin(), closed.end(), true) == closed.end()) return false;
  const auto hit = accel.intersect(ray);
  if (!hit || !closed[hit->mesh]) return false;
  const TriangleMesh& mesh = scene.meshes[hit->mesh];
  const Vec3 a = mesh.vertex(hit->face, 0);
  return dot(cross(mesh.vertex(hit->face, 1) - a, mesh.vertex(hit->face, 2) - a), ray.direction) > 0;
}

class Linker {
 public:
  // radiosity and irradiance: per node, from the last solve (or the first guess).
  Linker(const Hierarchy& h, const trace::EmbreeScene& accel, const Scene& scene, const std::vector<bool>& closed,
         const std::vector<Rgb>& radiosity,
         const std::vector<Rgb>& irradiance, double tolerance, double darkest, const SolveOptions& options,
         std::atomic<std::int64_t>& budget)
      : h_(h), accel_(accel), scene_(scene), closed_(closed), b_(radiosity), h_irr_(irradiance), tolerance_(tolerance), darkest_(darkest),
        options_(options), budget_(budget) {}

  void refine(std::uint32_t r, std::uint32_t s, std::vector<Link>& out) const {
    const HierarchyNode& rn = h_.nodes[r];
    const HierarchyNode& sn = h_.nodes[s];
    if (rn.root == sn.root || !(rn.area > 0) || !(sn.area > 0)) return;
    if (!faces(rn, sn) || !faces(sn, rn)) return;  // no point of one is in front of the other
    // A node that reaches behind the other's plane sees it from part of itself only, which
    // a few points of it cannot tell: split it until the part is a leaf or the straddling ends.
    const bool r_straddles = behind(rn, sn), s_straddles = behind(sn, rn);
    if (((r_straddles && !rn.leaf()) || (s_straddles && !sn.leaf())) && budget_.load(std::memory_order_relaxed) > 0) {
      split(r, s, r_straddles && !rn.leaf(), out);
      return;
    }
    // The link's factor is the mean over the node of the factor to s, by the three-point rule
    // exact for quadratics (points at barycentric (2/3, 1/6, 1/6), halfway from the centroid
    // to each corner). The centroid's value joins them in bounding F's spread over the node.
    const double f_centre = factor_at(rn.centroid, rn.normal, sn);
    double f_min = f_centre, f_max = f_centre, f_mean = 0;
    for (const Vec3& corner : rn.corners) {
      const double f = factor_at((rn.centroid + corner) * 0.5f, rn.normal, sn);
      f_min = std::min(f_min, f);
      f_max = std::max(f_max, f);
      f_mean += f / 3;
    }
    if (!(f_max > 0)) return;
    // Errors in irradiance at r, against the tolerance times r's own irradiance (a relative
    // criterion: a dim wall's light is as exact as a bright one's; light bounced off bright
    // spots reaches dim surfaces through many small links whose errors share a sign).
    const double bs = b_[s].luminance();
    const double receiver_error = bs * (f_max - f_min);
    double source_error = 0;
    if (!sn.leaf()) {
      double lo = b_[sn.first_child].luminance(), hi = lo;
      for (std::uint32_t c = sn.first_child + 1; c < sn.first_child + 4; ++c) {
        lo = std::min(lo, double(b_[c].luminance()));
        hi = std::max(hi, double(b_[c].luminance()));
      }
      source_error = f_mean * (hi - lo);
    }
    const bool black = !(rn.reflectance.luminance() > 0);  // what it gets changes nothing
    const double allowed = tolerance_ * std::max(double(h_irr_[r].luminance()), darkest_);
    const bool refinable = !black && budget_.load(std::memory_order_relaxed) > 0;
    if (refinable && std::max(receiver_error, source_error) > allowed && split(r, s, receiver_error >= source_error, out))
      return;
    const float v = visibility(rn, sn, r, s);
    if (v <= 0) return;
    // A partly hidden source whose light matters: split where the shadow boundary is.
    if (refinable && v < 1 && bs * f_max > allowed && split(r, s, rn.area >= sn.area, out)) return;
    // The link ends at the source's children where it has them, each with its own factor
    // (their sum is F: contour integrals add): then the gather sees how B varies over the
    // source to first order, which the source's mean alone would not. Light from the bright
    // part of a source reaches the receivers facing that part most (the floor's pool of light
    // under the lamp, seen by the ceiling above it): with the mean alone, a dim surface
    // receiving from a bright one came out a few percent dark.
    const std::size_t before = out.size();
    if (sn.leaf()) {
      out.push_back({r, s, float(f_mean) * v});
    } else {
      // Each child's share from r's centroid alone, scaled so that the four add up to the
      // three-point mean: a quarter of the evaluations, and the link's total unchanged.
      double f[4], sum = 0;
      for (std::uint32_t k = 0; k < 4; ++k) sum += f[k] = factor_at(rn.centroid, rn.normal, h_.nodes[sn.first_child + k]);
      for (std::uint32_t k = 0; k < 4; ++k) {
        const double share = sum > 0 ? f[k] / sum : 0.25;
        if (share > 0) out.push_back({r, sn.first_child + k, float(f_mean * share) * v});
      }
    }
    budget_.fetch_sub(std::int64_t(out.size() - before), std::memory_order_relaxed);
  }

 private:
  // Whether any corner of a lies in front of b's plane.
  static bool faces(const HierarchyNode& a, const HierarchyNode& b) {
    const float scale = 1e-6f * std::sqrt(b.area);
    for (const Vec3& c : a.corners)
      if (dot(b.normal, c - b.centroid) > scale) return true;
    return false;
  }

  // Whether any corner of a lies behind b's plane.
  static bool behind(const HierarchyNode& a, const HierarchyNode& b) {
    const float scale = 1e-6f * std::sqrt(b.area);
    for (const Vec3& c : a.corners)
      if (dot(b.normal, c - b.centroid) < -scale) return true;
    return false;
  }

  // Links the children of r (receiver_first) or of s instead, whichever can split; false when
  // both are leaves.
  bool split(std::uint32_t r, std::uint32_t s, bool receiver_first, std::vector<Link>& out) const {
    const HierarchyNode& rn = h_.nodes[r];
    const HierarchyNode& sn = h_.nodes[s];
    const bool split_receiver = !rn.leaf() && (receiver_first || sn.leaf());
    if (!split_receiver && sn.leaf()) return false;
    for (std::uint32_t k = 0; k < 4; ++k) {
      if (split_receiver) refine(rn.first_child + k, s, out);
      else refine(r, sn.first_child + k, out);
    }
    return true;
  }

  // The fraction of rays between random points of r and s that nothing blocks (1 without
  // visibility rays). Seeded by the pair, so linking is the same for any thread count.
  float visibility(const HierarchyNode& rn, const HierarchyNode& sn, std::uint32_t r, std::uint32_t s) const {
    const int n = options_.visibility_rays;
    if (n <= 0) return 1;
    Rng rng(mix_bits(options_.seed ^ (std::uint64_t(r) << 32) ^ s), 3);
    double total = 0, visible = 0;
    bool tested = false;
    for (int k = 0; k < n; ++k) {
      const Vec3 p = sample_triangle(rn.corners, {(float(k) + rng.next_float()) / float(n), rng.next_float()});
      const Vec3 q = sample_triangle(sn.corners, rng.next_vec2());
      const Vec3 d = q - p;
      const float dist = length(d);
      if (!(dist > 0)) continue;
      const Vec3 dir = d / dist;
      const float cos_r = dot(dir, rn.normal), cos_s = -dot(dir, sn.normal);
      if (cos_r <= 0 || cos_s <= 0) continue;  // behind one of them
      // Each ray counts by the kernel between its two points: close pairs carry more of the
      // transport and are seldom blocked, so an unweighted fraction would be low.
      const double kernel = double(cos_r) * cos_s / (double(dist) * dist);
      const Ray ray = trace::spawn_shadow_ray(p, rn.normal, dir, dist);
      tested = true;
      if (!accel_.occluded(ray)) {
        total += kernel;
        visible += kernel;
      } else if (!starts_inside_closed_mesh(accel_, scene_, closed_, ray)) {
        // Blocked rays from points inside a closed object are left out: a node's radiosity is
        // that of its exposed part (what the camera can see), and the hidden part's share of
        // the power is taken off where light comes from it, by the rays that arrive at it
        // blocked. Counting it here too would take it off twice.
        total += kernel;
      }
    }
    // No ray tested: the two see each other only at grazing angles, as F says; every ray from
    // inside an object: r has no exposed point here, and receives nothing.
    return total > 0 ? float(visible / total) : tested ? 0 : 1;
  }

  const Hierarchy& h_;
  const trace::EmbreeScene& accel_;
  const Scene& scene_;
  const std::vector<bool>& closed_;
  const std::vector<Rgb>& b_;
  const std::vector<Rgb>& h_irr_;
  double tolerance_, darkest_;
  const SolveOptions& options_;
  std::atomic<std::int64_t>& budget_;  // links still allowed; at or below 0: no more refining
};

// Links from every root to every other, sorted by receiver; link_begin[r] .. link_begin[r+1]
// are node r's.
struct Links {
  std::vector<Link> links;
  std::vector<std::uint32_t> begin;
};

Links link_all(const Hierarchy& h, const trace::EmbreeScene& accel, const Scene& scene, const std::vector<bool>& closed,
               const std::vector<Rgb>& radiosity, const std::vector<Rgb>& irradiance, double tolerance, double darkest,
               const SolveOptions& options, bool& interrupted) {
  std::atomic<std::int64_t> budget{std::int64_t(std::min<std::size_t>(options.max_links, std::size_t(1) << 62))};
  const Linker linker(h, accel, scene, closed, radiosity, irradiance, tolerance, darkest, options, budget);
  std::vector<std::vector<Link>> per_root(h.root_count);
  std::atomic<bool> stop{false};
  tbb::parallel_for(std::size_t(0), h.root_count, [&](std::size_t r) {
    if (stop.load(std::memory_order_relaxed) || (interrupt_requested() && (stop = true))) return;
    for (std::size_t s = 0; s < h.root_count; ++s)
      if (s != r) linker.refine(std::uint32_t(r), std::uint32_t(s), per_root[r]);
  });
  interrupted = stop.load();
  Links out;
  std::size_t total = 0;
  for (const auto& v : per_root) total += v.size();
  out.links.reserve(total);
  for (auto& v : per_root) out.links.insert(out.links.end(), v.begin(), v.end());
  std::stable_sort(out.links.begin(), out.links.end(), [](const Link& a, const Link& b) { return a.receiver < b.receiver; });
  out.begin.assign(h.nodes.size() + 1, 0);
  for (const Link& l : out.links) ++out.begin[l.receiver + 1];
  for (std::size_t i = 0; i < h.nodes.size(); ++i) out.begin[i + 1] += out.begin[i];
  return out;
}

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

double channel_sum(Rgb c) { return double(c.r) + double(c.g) + double(c.b); }

// The first leaf below node `id` (its element tells the node's mesh).
std::uint32_t first_leaf(const Hierarchy& h, std::uint32_t id) {
  while (!h.nodes[id].leaf()) id = h.nodes[id].first_child;
  return h.nodes[id].element;
}

// Jacobi sweeps of gather and push-pull until the change of power in a sweep is below the
// convergence threshold; b is the start and the result. Returns the sweeps made.
std::size_t iterate(const Hierarchy& h, const std::vector<float>& exposed, const Links& links, double emitted,
                    const SolveOptions& options, std::vector<Rgb>& b, std::vector<Rgb>& irradiance, ProgressBar& bar,
                    Solution& s) {
  std::vector<Rgb> gathered(h.nodes.size()), next(h.nodes.size());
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
  if (h.root_count > kMaxHierarchyRoots)
    throw std::invalid_argument("hierarchical radiosity links every pair of source triangles, and this scene has " +
                                std::to_string(h.root_count) + " source triangles (at most " + std::to_string(kMaxHierarchyRoots) +
                                "); use --solver progressive");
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
    // The first linking's guess: every node reflects the radiosity of a uniform, closed room
    // of the scene's area and mean reflectance, B = rho E_total / (A (1 - rho_mean)).
    const Rgb rho_mean = reflectance_sum / float(area);
    const Rgb e = emitted / float(area);
    const Rgb reflected(e.r / std::max(0.05f, 1 - rho_mean.r), e.g / std::max(0.05f, 1 - rho_mean.g),
                        e.b / std::max(0.05f, 1 - rho_mean.b));
    std::vector<Rgb> b(h.nodes.size()), irradiance(h.nodes.size(), reflected);
    for (std::size_t i = 0; i < h.nodes.size(); ++i) b[i] = h.nodes[i].exitance + h.nodes[i].reflectance * reflected;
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
      const Links links = link_all(h, accel, elements.scene, closed, b, irradiance, tolerance, 1e-3 * mean / area, options,
                                   interrupted);
      if (interrupted) {
        s.interrupted = true;
        break;
      }
      s.links = links.links.size();
      for (std::size_t i = 0; i < h.nodes.size(); ++i) own[i] = float(links.begin[i + 1] - links.begin[i]);
      s.steps += iterate(h, exposed, links, s.emitted_power, options, b, irradiance, bar, s);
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
