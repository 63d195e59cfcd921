#include "radiant/render/radiosity/linking.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "radiant/math/rng.h"
#include "radiant/render/radiosity/form_factors.h"
#include "radiant/render/trace/embree_scene.h"
#include "radiant/render/trace/surface.h"
#include "radiant/scene/scene.h"
#include "radiant/util/interrupt.h"

namespace radiant::radiosity {

Vec3 sample_triangle(const std::array<Vec3, 3>& t, Vec2 u) {
  const float s = std::sqrt(u.x);
  const float b0 = 1 - s, b1 = u.y * s;
  return t[0] * b0 + t[1] * b1 + t[2] * (1 - b0 - b1);
}

bool starts_inside_closed_mesh(const trace::EmbreeScene& accel, const Scene& scene, const std::vector<bool>& closed,
                               const Ray& ray) {
  if (std::find(closed.begin(), closed.end(), true) == closed.end()) return false;
  const auto hit = accel.intersect(ray);
  if (!hit || !closed[hit->mesh]) return false;
  const TriangleMesh& mesh = scene.meshes[hit->mesh];
  const Vec3 a = mesh.vertex(hit->face, 0);
  return dot(cross(mesh.vertex(hit->face, 1) - a, mesh.vertex(hit->face, 2) - a), ray.direction) > 0;
}

namespace {

// The unoccluded form factor from the point p (normal n) to node s; 0 behind s.
double factor_at(Vec3 p, Vec3 n, const HierarchyNode& s) {
  if (dot(s.normal, p - s.centroid) <= 0) return 0;
  return point_to_polygon(p, n, s.corners);
}

class Linker {
 public:
  Linker(const LinkingScene& in, const std::vector<Rgb>& radiosity, const std::vector<Rgb>& irradiance, double tolerance,
         double darkest, const SolveOptions& options, std::atomic<std::int64_t>& budget)
      : h_(in.hierarchy), cl_(in.clusters), accel_(in.accel), scene_(in.scene), closed_(in.closed), exposed_(in.exposed), b_(radiosity),
        h_irr_(irradiance), tolerance_(tolerance), darkest_(darkest), options_(options), budget_(budget),
        cluster_base_(std::uint32_t(in.hierarchy.nodes.size())) {}

  // Receiver r (a surface node) against cluster c: one link when the cluster is far and
  // uniform enough, else against its two children (clusters, or roots for refine()).
  void refine_cluster(std::uint32_t r, std::uint32_t c, std::vector<Link>& out) const {
    const HierarchyNode& rn = h_.nodes[r];
    const Cluster& cn = cl_.nodes[c];
    if (!(rn.area > 0) || !(cn.area > 0)) return;
    const float height = dot(rn.normal, cn.center - rn.centroid);
    if (height < -cn.radius) return;  // all of it behind r's plane
    float r_radius = 0;
    for (const Vec3& corner : rn.corners) r_radius = std::max(r_radius, length(corner - rn.centroid));
    // The receiver's points are at least this far from the cluster's centre.
    const float d_min = length(cn.center - rn.centroid) - r_radius;
    const bool refinable = rn.reflectance.luminance() > 0 && budget_.load(std::memory_order_relaxed) > 0;
    // Far (outside its sphere, which lies wholly in front of r's plane) and small for its
    // distance, which the point error below, of order (R / d)^2 relative, asks for: then one
    // link may do. (The pre-test spares near clusters the evaluation.)
    const double ratio = double(cn.radius) / std::max(d_min, 1e-30f);
    if (d_min > cn.radius && height > cn.radius && (!refinable || ratio * ratio < 25 * tolerance_)) {
      const std::uint32_t id = cluster_base_ + c;
      // F at r's centroid and at its three quadrature points (as refine() takes them), from
      // the cluster's two children (exact polygon factors for triangles): the link's. The
      // cluster as one point gives another value; their difference estimates what the point
      // approximation gets wrong (the children's, a few times less).
      const Vec3 points[4] = {rn.centroid, (rn.centroid + rn.corners[0]) * 0.5f, (rn.centroid + rn.corners[1]) * 0.5f,
                              (rn.centroid + rn.corners[2]) * 0.5f};
      double f_min = 0, f_max = 0, f_mean = 0, point_difference = 0;
      float spread = 0;
      for (int k = 0; k < 4; ++k) {
        double f = 0;
        for (const std::uint32_t child : cn.children) {
          float child_spread = 0;
          // A triangle's factor scaled to its exposed part, as the clusters' P counts it.
          const std::uint32_t root = child & ~Cluster::kRootBit;
          f += child & Cluster::kRootBit
                   ? factor_at(points[k], rn.normal, h_.nodes[root]) * (exposed_[root] / std::max(h_.nodes[root].area, 1e-30f))
                   : cluster_factor(points[k], rn.normal, child, &child_spread);
          spread = std::max(spread, child_spread);
        }
        point_difference = std::max(point_difference, std::abs(f - cluster_factor(points[k], rn.normal, c)));
        f_min = k == 0 ? f : std::min(f_min, f);
        f_max = k == 0 ? f : std::max(f_max, f);
        if (k > 0) f_mean += f / 3;
      }
      const double bs = b_[id].luminance();
      // Errors in r's irradiance: treating the children as points, their projected areas'
      // interpolation, the cluster's mean B for its children's, and F's spread over r.
      const double point_error = bs * point_difference;
      const double orientation_error = bs * spread / (kPi * double(d_min) * d_min);
      double lo = b_[child_id(cn.children[0])].luminance(), hi = lo;
      lo = std::min(lo, double(b_[child_id(cn.children[1])].luminance()));
      hi = std::max(hi, double(b_[child_id(cn.children[1])].luminance()));
      const double source_error = f_max * (hi - lo);
      const double receiver_error = bs * (f_max - f_min);
      // The point and projected-area errors have one sign over many links (a concave cap's
      // points sit nearer the receiver than its members): each is held to the tolerance
      // times the link's own transfer, so that their sum is held to the tolerance times the
      // irradiance. The others change sign from link to link, and are held as refine()'s.
      const double systematic = std::max(point_error, orientation_error);
      const double error = std::max(systematic, source_error);
      const double allowed = tolerance_ * std::max(double(h_irr_[r].luminance()), darkest_);
      if (!refinable || (std::max(source_error, receiver_error) <= allowed && systematic <= tolerance_ * bs * f_mean)) {
        if (!(f_mean > 0)) return;
        const float v = cluster_visibility(rn, cn, r, c);
        if (v > 0) {
          out.push_back({r, id, float(f_mean) * v});
          budget_.fetch_sub(1, std::memory_order_relaxed);
        }
        return;
      }
      if (receiver_error > error && !rn.leaf()) {
        for (std::uint32_t k = 0; k < 4; ++k) refine_cluster(rn.first_child + k, c, out);
        return;
      }
    }
    // A receiver larger than the cluster and too large to be far from it, though its centre is
    // (a wall's quadtree node seeing an object of many triangles): its children may be far.
    const float d_centres = d_min + r_radius;
    if (!rn.leaf() && cn.count > 64 && r_radius > cn.radius && d_centres > 3 * cn.radius && budget_.load(std::memory_order_relaxed) > 0) {
      for (std::uint32_t k = 0; k < 4; ++k) refine_cluster(rn.first_child + k, c, out);
      return;
    }
    for (const std::uint32_t child : cn.children) {
      if (child & Cluster::kRootBit) refine(r, child & ~Cluster::kRootBit, out);
      else refine_cluster(r, child, out);
    }
  }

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
    if (options_.visibility_rays <= 0) return 1;
    Rng rng(mix_bits(options_.seed ^ (std::uint64_t(r) << 32) ^ s), 3);
    return weighted_visibility(rn, rng, [&](Rng&) -> const HierarchyNode& { return sn; });
  }

  // Shadow rays from stratified random points of r to random points of the triangle target(rng)
  // picks for each (the source, or a cluster's member), each counted by the kernel
  // cos cos / d^2 between its two points and only where both face each other: close pairs carry
  // more of the transport and are seldom blocked, so an unweighted fraction would be low.
  // Returns the visible share of the kernel.
  template <class Target>
  float weighted_visibility(const HierarchyNode& rn, Rng& rng, Target&& target) const {
    const int n = options_.visibility_rays;
    double total = 0, visible = 0;
    bool tested = false;
    for (int k = 0; k < n; ++k) {
      const Vec3 p = sample_triangle(rn.corners, {(float(k) + rng.next_float()) / float(n), rng.next_float()});
      const HierarchyNode& sn = target(rng);
      const Vec3 d = sample_triangle(sn.corners, rng.next_vec2()) - p;
      const float dist = length(d);
      if (!(dist > 0)) continue;
      const Vec3 dir = d / dist;
      const float cos_r = dot(dir, rn.normal), cos_s = -dot(dir, sn.normal);
      if (cos_r <= 0 || cos_s <= 0) continue;  // behind one of them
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
    // No ray tested: the two see each other only at grazing angles, as F says (or every point
    // of a cluster sampled faced away, where P is small too); every ray from inside an object:
    // r has no exposed point here, and receives nothing.
    return total > 0 ? float(visible / total) : tested ? 0 : 1;
  }

  // The node or cluster id of a cluster's child.
  std::uint32_t child_id(std::uint32_t child) const {
    return child & Cluster::kRootBit ? child & ~Cluster::kRootBit : cluster_base_ + child;
  }

  // The unoccluded form factor from the point p (normal n) to cluster c as a point source of
  // projected area P (clusters.h), 0 where c's centre is behind p; `spread` as P's.
  double cluster_factor(Vec3 p, Vec3 n, std::uint32_t c, float* spread = nullptr) const {
    const Vec3 d = cl_.nodes[c].center - p;
    const double d2 = double(length_squared(d));
    if (!(d2 > 0)) return 0;
    const Vec3 w = d / float(std::sqrt(d2));
    const double cos_r = dot(n, w);
    if (cos_r <= 0) return 0;
    return double(cl_.projected_area(c, -w, spread)) * cos_r / (kPi * d2);
  }

  // weighted_visibility() to random points of c's members (by area), counted only where the
  // member faces r: with P, which counts every member facing a direction whether hidden or
  // not, V P is the visible projected area; so V takes off what hides the cluster and what its
  // members hide of one another (a table top over the floor).
  float cluster_visibility(const HierarchyNode& rn, const Cluster& cn, std::uint32_t r, std::uint32_t c) const {
    if (options_.visibility_rays <= 0) return 1;
    Rng rng(mix_bits(options_.seed ^ (std::uint64_t(r) << 32) ^ (cluster_base_ + c) ^ 0x9e3779b97f4a7c15ull), 7);
    return weighted_visibility(rn, rng, [&](Rng& g) -> const HierarchyNode& { return h_.nodes[member_at(cl_, cn, g.next_float())]; });
  }

  const Hierarchy& h_;
  const Clusters& cl_;
  const trace::EmbreeScene& accel_;
  const Scene& scene_;
  const std::vector<bool>& closed_;
  const std::vector<float>& exposed_;
  const std::vector<Rgb>& b_;
  const std::vector<Rgb>& h_irr_;
  double tolerance_, darkest_;
  const SolveOptions& options_;
  std::atomic<std::int64_t>& budget_;  // links still allowed; at or below 0: no more refining
  std::uint32_t cluster_base_;          // the id of cluster 0 in links and radiosities
};

}  // namespace

Links link_all(const LinkingScene& in, const std::vector<Rgb>& radiosity, const std::vector<Rgb>& irradiance,
               double tolerance, double darkest, const SolveOptions& options, bool& interrupted) {
  const Hierarchy& h = in.hierarchy;
  std::atomic<std::int64_t> budget{std::int64_t(std::min<std::size_t>(options.max_links, std::size_t(1) << 62))};
  const Linker linker(in, radiosity, irradiance, tolerance, darkest, options, budget);
  std::vector<std::vector<Link>> per_root(h.root_count);
  std::atomic<bool> stop{false};
  tbb::parallel_for(std::size_t(0), h.root_count, [&](std::size_t r) {
    if (stop.load(std::memory_order_relaxed) || (interrupt_requested() && (stop = true))) return;
    if (!options.clusters) {
      for (std::size_t s = 0; s < h.root_count; ++s)
        if (s != r) linker.refine(std::uint32_t(r), std::uint32_t(s), per_root[r]);
    } else if (!in.clusters.nodes.empty()) {
      linker.refine_cluster(std::uint32_t(r), 0, per_root[r]);
    }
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

}  // namespace radiant::radiosity
