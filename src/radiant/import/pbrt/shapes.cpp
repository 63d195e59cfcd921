#include "radiant/import/pbrt/shapes.h"

#include <cmath>
#include <filesystem>

#include "radiant/math/transform.h"
#include "radiant/import/common/scene_text.h"
#include "radiant/import/mesh/mesh_file.h"
#include "radiant/scene/scene_error.h"
#include "radiant/geometry/shapes.h"

namespace radiant {

namespace {

// Tessellation of the curved quadrics: fine enough that silhouettes look round at film
// resolutions, coarse enough to stay cheap.
constexpr int kSegments = 64;

[[noreturn]] void fail(const PbrtParam& p, const std::string& what) {
  throw SceneError(p.place.str(), "", "parameter \"" + p.declaration() + "\": " + what);
}

const PbrtParam& required(const PbrtParams& params, const std::string& name, const std::string& shape,
                          const PbrtPlace& place) {
  const PbrtParam* p = params.find(name);
  if (!p) throw SceneError(place.str(), "", "Shape \"" + shape + "\" needs parameter \"" + name + "\"");
  return *p;
}

// Vertex indices, checked against the vertex count; `corners` per face (3 or 4).
std::vector<std::uint32_t> checked_indices(const PbrtParams& params, std::size_t vertices, std::size_t corners,
                                           const std::string& shape, const PbrtPlace& place) {
  std::vector<std::uint32_t> out;
  if (!params.has("indices")) {
    // pbrt allows leaving the indices out for exactly one face.
    if (vertices != corners)
      throw SceneError(place.str(), "", "Shape \"" + shape + "\" without \"indices\" must have exactly " +
                                            std::to_string(corners) + " vertices");
    for (std::uint32_t i = 0; i < corners; ++i) out.push_back(i);
    return out;
  }
  const PbrtParam& p = *params.find("indices");
  const auto raw = params.integers("indices");
  if (raw.size() % corners != 0) fail(p, "the number of indices is not a multiple of " + std::to_string(corners));
  out.reserve(raw.size());
  for (long long i : raw) {
    if (i < 0 || static_cast<unsigned long long>(i) >= vertices)
      fail(p, "index " + std::to_string(i) + " is out of range (" + std::to_string(vertices) + " vertices)");
    out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

// N and uv must have one entry per vertex; uvs that do not are dropped, as pbrt does.
void attach_normals_and_uvs(TriangleMesh& mesh, const PbrtParams& params, const std::string& shape,
                            ImportReport& report) {
  if (params.has("N")) {
    const PbrtParam& p = *params.find("N");
    auto n = params.vec3s("N");
    if (n.size() != mesh.positions.size())
      fail(p, std::to_string(n.size()) + " normals for " + std::to_string(mesh.positions.size()) + " vertices");
    mesh.normals = std::move(n);
  }
  for (const char* name : {"uv", "st"}) {
    if (!params.has(name)) continue;
    auto uv = params.vec2s(name);
    if (uv.size() == mesh.positions.size()) {
      mesh.uvs = std::move(uv);
    } else {
      report.count("Shape \"" + shape + "\" uv count differs from P (uvs dropped)");
    }
  }
}

std::vector<Vec3> positions(const PbrtParams& params, const std::string& shape, const PbrtPlace& place) {
  const PbrtParam& p = required(params, "P", shape, place);
  auto v = params.vec3s("P");
  if (v.empty()) fail(p, "no vertices");
  if (v.size() > std::size_t(UINT32_MAX)) fail(p, "too many vertices");
  return v;
}

TriangleMesh triangle_mesh(const PbrtParams& params, const PbrtPlace& place, ImportReport& report) {
  TriangleMesh m;
  m.positions = positions(params, "trianglemesh", place);
  const auto idx = checked_indices(params, m.positions.size(), 3, "trianglemesh", place);
  for (std::size_t i = 0; i < idx.size(); i += 3) m.triangles.push_back({idx[i], idx[i + 1], idx[i + 2]});
  attach_normals_and_uvs(m, params, "trianglemesh", report);
  return m;
}

// Each bilinear patch (p00, p10, p01, p11) as two triangles, exact where the patch is flat. Its
// front is dP/du x dP/dv, u from p00 to p10 and v from p00 to p01, as in pbrt.
TriangleMesh bilinear_mesh(const PbrtParams& params, const PbrtPlace& place, ImportReport& report) {
  TriangleMesh m;
  m.positions = positions(params, "bilinearmesh", place);
  const auto idx = checked_indices(params, m.positions.size(), 4, "bilinearmesh", place);
  for (std::size_t i = 0; i < idx.size(); i += 4) {
    const std::uint32_t p00 = idx[i], p10 = idx[i + 1], p01 = idx[i + 2], p11 = idx[i + 3];
    m.triangles.push_back({p00, p10, p11});
    m.triangles.push_back({p00, p11, p01});
  }
  attach_normals_and_uvs(m, params, "bilinearmesh", report);
  return m;
}

TriangleMesh ply_mesh(const PbrtParams& params, const std::string& base_dir, const PbrtPlace& place,
                      ImportReport& report) {
  const PbrtParam& p = required(params, "filename", "plymesh", place);
  const std::string name = params.string("filename", "");
  std::filesystem::path path(name);
  if (path.is_relative() && !base_dir.empty()) path = std::filesystem::path(base_dir) / path;
  // pbrt shades a PLY without normals flat; crease angle 0 keeps only coplanar faces together.
  MeshFileOptions options;
  options.crease_angle_degrees = 0;
  LoadedMesh loaded;
  try {
    loaded = load_mesh_file(path.string(), options, &report);
  } catch (const SceneError& e) {
    fail(p, e.what());
  }
  if (loaded.duplicate_triangles_removed > 0) report.count("plymesh duplicate triangles (dropped)");
  for (const char* n : {"displacement", "edgelength"})
    if (params.has(n)) {
      params.find(n);
      report.count("Shape \"plymesh\" \"" + std::string(n) + "\"");
    }
  TriangleMesh m = std::move(loaded.mesh);
  m.face_material.clear();
  return m;
}

void warn_partial(const PbrtParams& params, const std::string& shape, const char* name, double full,
                  ImportReport& report) {
  if (params.has(name) && params.number(name, full) != full)
    report.count("Shape \"" + shape + "\" \"" + name + "\" (full shape used)");
}

double positive(const PbrtParams& params, const std::string& name, double fallback) {
  const double v = params.number(name, fallback);
  if (!(v > 0)) fail(*params.find(name), "must be > 0");
  return v;
}

TriangleMesh sphere(const PbrtParams& params, ImportReport& report) {
  const double r = positive(params, "radius", 1);
  warn_partial(params, "sphere", "zmin", -r, report);
  warn_partial(params, "sphere", "zmax", r, report);
  warn_partial(params, "sphere", "phimax", 360, report);
  return make_uv_sphere({0, 0, 0}, static_cast<float>(r), kSegments, kSegments / 2);
}

// pbrt's disk lies in the plane z = height facing +z.
TriangleMesh disk(const PbrtParams& params, ImportReport& report) {
  // Compared as the floats the disk is made of: radii that differ only in double precision
  // would pass a double check and then meet (found by the pbrt fuzzer).
  const float r = static_cast<float>(positive(params, "radius", 1));
  if (!(r > 0 && std::isfinite(r))) fail(*params.find("radius"), "must be > 0 and within float range");
  const float inner = static_cast<float>(params.number("innerradius", 0));
  if (!(inner >= 0 && inner < r)) fail(*params.find("innerradius"), "must be in [0, radius)");
  warn_partial(params, "disk", "phimax", 360, report);
  const float h = static_cast<float>(params.number("height", 0));
  return make_disk({0, 0, h}, {0, 0, 1}, r, inner, kSegments);
}

// pbrt's cylinder runs along z from zmin to zmax, open at both ends.
TriangleMesh cylinder(const PbrtParams& params, ImportReport& report) {
  const double r = positive(params, "radius", 1);
  const double zmin = params.number("zmin", -1), zmax = params.number("zmax", 1);
  if (!(zmax > zmin)) throw SceneError(params.find("zmax") ? params.find("zmax")->place.str() : "<pbrt>", "",
                                       "Shape \"cylinder\": zmax must be greater than zmin");
  warn_partial(params, "cylinder", "phimax", 360, report);
  TriangleMesh m = make_cylinder({0, static_cast<float>((zmin + zmax) / 2), 0}, static_cast<float>(r),
                                 static_cast<float>(zmax - zmin), kSegments, false);
  // Radiant's cylinder stands on y; a quarter turn about x takes y to z.
  const Transform turn = Transform::rotate(kPi / 2, {1, 0, 0});
  for (Vec3& p : m.positions) p = turn.point(p);
  for (Vec3& n : m.normals) n = turn.vector(n);
  return m;
}

}  // namespace

std::optional<PbrtShape> pbrt_shape(const std::string& type, const PbrtParams& params, const std::string& base_dir,
                                    const PbrtPlace& place, ImportReport& report) {
  const std::string context = "Shape \"" + type + "\"";
  PbrtShape shape;
  if (type == "trianglemesh") {
    shape.mesh = triangle_mesh(params, place, report);
  } else if (type == "bilinearmesh") {
    shape.mesh = bilinear_mesh(params, place, report);
  } else if (type == "plymesh") {
    shape.mesh = ply_mesh(params, base_dir, place, report);
  } else if (type == "sphere" || type == "disk" || type == "cylinder") {
    shape.mesh = type == "sphere" ? sphere(params, report)
                 : type == "disk" ? disk(params, report)
                                  : cylinder(params, report);
    shape.quadric = true;
  } else {
    report.count(context);
    for (const PbrtParam* p : params.unused()) p->used = true;
    return std::nullopt;
  }
  count_unused(report, context, params);
  return shape;
}

}  // namespace radiant
