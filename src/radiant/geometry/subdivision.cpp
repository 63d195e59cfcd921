#include "radiant/geometry/subdivision.h"

// OpenSubdiv stays in this file: its headers are heavy and pull in its own Vec-free world.
#include <opensubdiv/far/error.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>
#include <opensubdiv/sdc/crease.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace radiant {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

// ---------------------------------------------------------------- OpenSubdiv's messages
// OpenSubdiv reports through global callbacks that print by default. They are pointed once at
// a per-thread slot, so a refusal can be rethrown with OpenSubdiv's own words.
thread_local std::string osd_message;

void keep_error(Far::ErrorType, const char* message) { osd_message = message; }
void keep_warning(const char* message) { osd_message = message; }

void capture_osd_messages() {
  static std::once_flag once;
  std::call_once(once, [] {
    Far::SetErrorCallback(keep_error);
    Far::SetWarningCallback(keep_warning);
  });
}

// ---------------------------------------------------------------- the cage's edges
Vec3 polygon_normal(const PolygonMesh& m, std::size_t first, std::uint32_t n) {
  // Newell's method: the area vector of the polygon, robust for non-planar and concave faces.
  Vec3 sum{0, 0, 0};
  for (std::uint32_t k = 0; k < n; ++k)
    sum += cross(m.positions[m.indices[first + k]], m.positions[m.indices[first + (k + 1) % n]]);
  return sum;
}

float angle_between(Vec3 a, Vec3 b) { return std::atan2(length(cross(a, b)), dot(a, b)); }

struct EdgeUse {
  std::uint32_t faces = 0;
  std::size_t first_face = 0, second_face = 0;
  bool first_forward = false;  // the first face runs from the lower vertex index to the higher
};

// A crease as OpenSubdiv takes it: (lower vertex, higher vertex) and a sharpness.
struct SharpEdge {
  std::uint64_t key;  // lower vertex << 32 | higher vertex
  float sharpness;
};

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
}

std::string edge_name(std::uint64_t key) {
  return "edge between vertices " + std::to_string(key >> 32) + " and " + std::to_string(key & 0xffffffffu);
}

// Checks that every edge has one or two faces traversing it in opposite directions, and returns
// the edges to sharpen: the cage's own creases (which must be edges), and infinitely sharp ones
// where faces meet at more than `crease_angle`; sorted by edge, the sharper kept where both name one.
std::vector<SharpEdge> check_edges_and_find_creases(const PolygonMesh& m, float crease_angle) {
  std::vector<Vec3> normal(m.face_count());
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  std::size_t first = 0;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const std::uint32_t n = m.face_sizes[f];
    normal[f] = polygon_normal(m, first, n);
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t a = m.indices[first + k], b = m.indices[first + (k + 1) % n];
      const std::uint64_t key = edge_key(a, b);
      EdgeUse& use = edges[key];
      if (use.faces == 2) fail(edge_name(key) + " has more than two faces (non-manifold)");
      if (use.faces == 1 && use.first_forward == (a < b))
        fail("faces " + std::to_string(use.first_face) + " and " + std::to_string(f) + " traverse the " +
             edge_name(key) + " the same way (their windings disagree)");
      (use.faces == 0 ? use.first_face : use.second_face) = f;
      if (use.faces == 0) use.first_forward = a < b;
      ++use.faces;
    }
    first += n;
  }
  std::map<std::uint64_t, float> sharp;  // ordered: hash order must not reach the output
  for (std::size_t c = 0; c < m.creases.size(); ++c) {
    const EdgeCrease& crease = m.creases[c];
    const std::uint64_t key = edge_key(crease.v0, crease.v1);
    if (!edges.count(key))
      fail("crease " + std::to_string(c) + ": vertices " + std::to_string(crease.v0) + " and " +
           std::to_string(crease.v1) + " are not joined by an edge");
    sharp[key] = std::max(sharp[key], crease.sharpness);
  }
  if (crease_angle < kPi)
    for (const auto& [key, use] : edges) {
      if (use.faces != 2) continue;
      const Vec3 n0 = normal[use.first_face], n1 = normal[use.second_face];
      if (length_squared(n0) == 0 || length_squared(n1) == 0) continue;  // degenerate: no opinion
      if (angle_between(n0, n1) > crease_angle) sharp[key] = kInfiniteSharpness;
    }
  std::vector<SharpEdge> out;
  for (const auto& [key, s] : sharp)
    if (s > 0) out.push_back({key, s});
  return out;
}

// ---------------------------------------------------------------- refinement
// A vertex as OpenSubdiv's primvar refiner wants it, in double so that eight levels of
// weighted sums add no visible error.
struct Point {
  double x = 0, y = 0, z = 0;
  void Clear() { x = y = z = 0; }
  void AddWithWeight(const Point& p, double w) {
    x += w * p.x;
    y += w * p.y;
    z += w * p.z;
  }
  Vec3 vec3() const { return {float(x), float(y), float(z)}; }
};

Vec3 cross_d(const Point& a, const Point& b) {
  return {float(a.y * b.z - a.z * b.y), float(a.z * b.x - a.x * b.z), float(a.x * b.y - a.y * b.x)};
}

std::unique_ptr<Far::TopologyRefiner> make_refiner(const PolygonMesh& cage,
                                                   const SubdivisionOptions& options,
                                                   const std::vector<SharpEdge>& sharp_edges) {
  std::vector<int> sizes(cage.face_sizes.begin(), cage.face_sizes.end());
  std::vector<int> indices(cage.indices.begin(), cage.indices.end());
  std::vector<int> creases;
  std::vector<float> sharpness;
  for (const SharpEdge& e : sharp_edges) {
    creases.push_back(static_cast<int>(e.key >> 32));
    creases.push_back(static_cast<int>(e.key & 0xffffffffu));
    sharpness.push_back(e.sharpness >= kInfiniteSharpness ? Sdc::Crease::SHARPNESS_INFINITE : e.sharpness);
  }

  Far::TopologyDescriptor desc;
  desc.numVertices = static_cast<int>(cage.positions.size());
  desc.numFaces = static_cast<int>(sizes.size());
  desc.numVertsPerFace = sizes.data();
  desc.vertIndicesPerFace = indices.data();
  desc.numCreases = static_cast<int>(sharpness.size());
  desc.creaseVertexIndexPairs = creases.data();
  desc.creaseWeights = sharpness.data();

  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(options.boundary == SubdivisionBoundary::edge_only
                                      ? Sdc::Options::VTX_BOUNDARY_EDGE_ONLY
                                      : Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  const Sdc::SchemeType scheme =
      options.scheme == SubdivisionScheme::loop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK;
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  capture_osd_messages();
  osd_message.clear();
  std::unique_ptr<Far::TopologyRefiner> refiner(
      Factory::Create(desc, Factory::Options(scheme, sdc)));
  if (!refiner) fail("OpenSubdiv refused the mesh: " + (osd_message.empty() ? "no reason given" : osd_message));
  return refiner;
}

// ---------------------------------------------------------------- normals across creases
int find_root(std::vector<int>& parent, int i) {
  while (parent[std::size_t(i)] != i) i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
  return i;
}

// Sorts the faces around vertex v into the sides that infinitely sharp edges (or a
// non-manifold vertex's separate fans) divide them into: group[i] is the side of the vertex's
// i-th face, numbered from 0; returns how many sides there are.
int group_faces_around(const Far::TopologyLevel& level, int v, std::vector<int>& group) {
  const auto vfaces = level.GetVertexFaces(v);
  const auto m = std::size_t(vfaces.size());
  group.assign(m, 0);
  bool sharp = level.IsVertexNonManifold(v);
  for (const int e : level.GetVertexEdges(v))
    sharp = sharp || (level.GetEdgeFaces(e).size() == 2 && Sdc::Crease::IsInfinite(level.GetEdgeSharpness(e)));
  if (!sharp) return 1;  // the common case: one smooth side
  // Faces stay together across every edge at v that is not infinitely sharp (union-find).
  std::vector<int> parent(m);
  std::iota(parent.begin(), parent.end(), 0);
  for (const int e : level.GetVertexEdges(v)) {
    const auto ef = level.GetEdgeFaces(e);
    if (ef.size() != 2 || Sdc::Crease::IsInfinite(level.GetEdgeSharpness(e))) continue;
    int a = -1, b = -1;
    for (int i = 0; i < vfaces.size(); ++i) {
      if (vfaces[i] == ef[0]) a = i;
      if (vfaces[i] == ef[1]) b = i;
    }
    if (a >= 0 && b >= 0) parent[std::size_t(find_root(parent, a))] = find_root(parent, b);
  }
  std::vector<int> number_of_root(m, -1);
  int groups = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const auto root = std::size_t(find_root(parent, int(i)));
    if (number_of_root[root] < 0) number_of_root[root] = groups++;
    group[i] = number_of_root[root];
  }
  return groups;
}

}  // namespace

std::size_t subdivided_face_count(const PolygonMesh& cage, SubdivisionScheme scheme, int levels) {
  std::size_t faces = 0;
  for (const std::uint32_t n : cage.face_sizes) {
    if (scheme == SubdivisionScheme::loop) faces += n - 2;   // fan triangles
    else faces += levels == 0 ? 1 : n;                        // the first level makes n quads
  }
  const int quartering = scheme == SubdivisionScheme::loop ? levels : std::max(levels - 1, 0);
  for (int l = 0; l < quartering && faces <= kMaxSubdividedFaces; ++l) faces *= 4;
  return faces;
}

TriangleMesh subdivide(const PolygonMesh& input, const SubdivisionOptions& options) {
  if (options.levels < 0 || options.levels > kMaxSubdivisionLevel)
    fail("subdivision level " + std::to_string(options.levels) + " is outside [0, " +
         std::to_string(kMaxSubdivisionLevel) + "]");
  check_polygon_mesh(input);
  const std::size_t face_count = subdivided_face_count(input, options.scheme, options.levels);
  if (face_count > kMaxSubdividedFaces)
    fail(std::to_string(options.levels) + " levels would make more than " +
         std::to_string(kMaxSubdividedFaces) + " faces; use fewer");

  // Loop's rules are for triangles only.
  const bool triangulate_first = options.scheme == SubdivisionScheme::loop && !input.all_triangles();
  PolygonMesh triangulated;
  if (triangulate_first) {
    const TriangleMesh t = triangulate(input);
    triangulated.name = input.name;
    triangulated.positions = input.positions;
    triangulated.creases = input.creases;
    for (const auto& tri : t.triangles) triangulated.indices.insert(triangulated.indices.end(), tri.begin(), tri.end());
    triangulated.face_sizes.assign(t.triangles.size(), 3);
  }
  const PolygonMesh& cage = triangulate_first ? triangulated : input;

  const auto refiner = make_refiner(cage, options, check_edges_and_find_creases(cage, options.crease_angle));

  // Catmull-Clark's limit masks assume quads around the vertex, so the limit is always taken
  // from a level >= 1. Refinement numbers the children of vertices first, in their parents'
  // order, and a child has its parent's limit point: the first vertices of level L + 1 are
  // level L's vertices as far as the limit is concerned.
  const int levels = options.levels;
  const int limit_level = std::max(levels, 1);
  Far::TopologyRefiner::UniformOptions uniform(limit_level);
  uniform.fullTopologyInLastLevel = true;  // Limit() and the crease search walk it
  refiner->RefineUniform(uniform);

  std::vector<Point> points(std::size_t(refiner->GetNumVerticesTotal()));
  for (std::size_t v = 0; v < cage.positions.size(); ++v) {
    const Vec3 p = cage.positions[v];
    points[v] = {p.x, p.y, p.z};
  }
  Far::PrimvarRefinerReal<double> primvars(*refiner);
  std::vector<std::size_t> level_start(std::size_t(limit_level) + 1, 0);
  for (int l = 1; l <= limit_level; ++l) {
    level_start[std::size_t(l)] = level_start[std::size_t(l - 1)] +
                                  std::size_t(refiner->GetLevel(l - 1).GetNumVertices());
    const Point* src = points.data() + level_start[std::size_t(l - 1)];
    Point* dst = points.data() + level_start[std::size_t(l)];
    primvars.Interpolate(l, src, dst);
  }
  const Far::TopologyLevel& finest = refiner->GetLevel(limit_level);
  const auto finest_count = std::size_t(finest.GetNumVertices());
  std::vector<Point> limit(finest_count), du(finest_count), dv(finest_count);
  {
    const Point* src = points.data() + level_start[std::size_t(limit_level)];
    Point* pos = limit.data();
    Point* tan1 = du.data();
    Point* tan2 = dv.data();
    primvars.Limit(src, pos, tan1, tan2);
  }

  const Far::TopologyLevel& level = refiner->GetLevel(levels);
  const auto vertex_count = std::size_t(level.GetNumVertices());
  std::vector<Vec3> positions(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v)
    positions[v] = options.limit_positions ? limit[v].vec3() : points[level_start[std::size_t(levels)] + v].vec3();

  // Each face's corners, and where its corners' output vertices will be recorded.
  const int faces = level.GetNumFaces();
  std::vector<std::size_t> corner_start(std::size_t(faces) + 1, 0);
  for (int f = 0; f < faces; ++f)
    corner_start[std::size_t(f) + 1] = corner_start[std::size_t(f)] + std::size_t(level.GetFaceVertices(f).size());
  std::vector<std::uint32_t> corner_vertex(corner_start.back());

  auto corner_angle = [&](int f, int k) {
    const auto fv = level.GetFaceVertices(f);
    const int n = fv.size();
    const Vec3 p = positions[std::size_t(fv[k])];
    return angle_between(positions[std::size_t(fv[(k + 1) % n])] - p, positions[std::size_t(fv[(k + n - 1) % n])] - p);
  };
  auto face_normal = [&](int f) {
    const auto fv = level.GetFaceVertices(f);
    Vec3 sum{0, 0, 0};
    for (int k = 0; k < fv.size(); ++k)
      sum += cross(positions[std::size_t(fv[k])], positions[std::size_t(fv[(k + 1) % fv.size()])]);
    const float len = length(sum);
    return len > 0 ? sum / len : Vec3(0, 0, 0);
  };

  TriangleMesh out;
  out.name = input.name;
  std::vector<int> group;  // per face around the current vertex: which side of the creases
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const auto vi = static_cast<int>(v);
    const auto vfaces = level.GetVertexFaces(vi);
    const auto vcorner = level.GetVertexFaceLocalIndices(vi);
    const int groups = group_faces_around(level, vi, group);
    // OpenSubdiv's tangents are oriented so that du x dv faces the side the faces wind towards
    // (the tests check that every normal is on the front of its faces).
    const Vec3 limit_normal = cross_d(du[v], dv[v]);
    for (int g = 0; g < groups; ++g) {
      Vec3 n = limit_normal;
      if (groups > 1 || length_squared(n) == 0) {  // one side of a crease, or no tangents
        n = Vec3(0, 0, 0);
        for (int i = 0; i < vfaces.size(); ++i)
          if (group[std::size_t(i)] == g) n += face_normal(vfaces[i]) * corner_angle(vfaces[i], vcorner[i]);
      }
      const float len = length(n);
      const auto index = static_cast<std::uint32_t>(out.positions.size());
      out.positions.push_back(positions[v]);
      out.normals.push_back(len > 0 ? n / len : Vec3(0, 0, 1));
      for (int i = 0; i < vfaces.size(); ++i)
        if (group[std::size_t(i)] == g) corner_vertex[corner_start[std::size_t(vfaces[i])] + std::size_t(vcorner[i])] = index;
    }
  }

  out.triangles.reserve(face_count * 2);
  for (int f = 0; f < faces; ++f) {
    const std::uint32_t* c = corner_vertex.data() + corner_start[std::size_t(f)];
    const auto n = corner_start[std::size_t(f) + 1] - corner_start[std::size_t(f)];
    if (n == 4) {
      // The shorter diagonal bends a non-planar quad least.
      const float d02 = length_squared(out.positions[c[2]] - out.positions[c[0]]);
      const float d13 = length_squared(out.positions[c[3]] - out.positions[c[1]]);
      if (d02 <= d13) {
        out.triangles.push_back({c[0], c[1], c[2]});
        out.triangles.push_back({c[0], c[2], c[3]});
      } else {
        out.triangles.push_back({c[1], c[2], c[3]});
        out.triangles.push_back({c[1], c[3], c[0]});
      }
    } else {
      for (std::size_t k = 1; k + 1 < n; ++k) out.triangles.push_back({c[0], c[k], c[k + 1]});
    }
  }
  return out;
}

}  // namespace radiant
