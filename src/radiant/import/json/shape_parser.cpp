// The geometry of an object: "shape" is mesh | triangles | quad | box | sphere | cylinder |
// cone | disk | torus | bezier | polygons, optionally made a subdivision surface ("subdivide").

#include <filesystem>

#include "radiant/import/mesh/bezier_file.h"
#include "radiant/geometry/crease_normals.h"
#include "radiant/import/mesh/mesh_file.h"
#include "radiant/scene/scene_error.h"
#include "radiant/import/json/scene_parsers.h"
#include "radiant/geometry/shapes.h"
#include "radiant/geometry/unit_direction.h"
#include "radiant/import/json/subdivision_parser.h"

namespace radiant {

namespace {

// Keys every object may have, whatever its shape.
const std::vector<std::string_view> kObjectKeys = {"shape", "name", "material", "transform",
                                                   "emission", "two_sided_emission", "subdivide"};

void allow_object_keys(const JsonNode& object, std::initializer_list<std::string_view> shape_keys) {
  std::vector<std::string_view> keys = kObjectKeys;
  keys.insert(keys.end(), shape_keys);
  object.allow_only(keys);
}

constexpr Bounds kCreaseDegrees{0, 180, false, false};

// A mesh file's triangles; with `cage`, also its polygons as they are (for "subdivide": a
// Catmull-Clark surface of the triangulated quads would be lumpy where the file has quads).
TriangleMesh parse_mesh_file(const JsonNode& object, const std::string& base_dir, PolygonMesh* cage = nullptr) {
  allow_object_keys(object, {"file", "crease_angle", "flat_normals"});
  MeshFileOptions options;
  options.crease_angle_degrees = object.number_or("crease_angle", kDefaultCreaseAngleDegrees, kCreaseDegrees);
  options.flat_normals = object.boolean_or("flat_normals", false);
  options.keep_polygons = cage != nullptr;
  const JsonNode file = object.at("file");
  const std::filesystem::path name = file.string();
  const bool as_given = name.is_absolute() || base_dir.empty();
  const std::string path = as_given ? name.string() : (std::filesystem::path(base_dir) / name).string();
  try {
    return load_mesh_reporting_removals(path, object.report(), options, cage);
  } catch (const SceneError& e) {
    file.fail(e.what());  // keeps the mesh file's own message, adds the scene file and place
  }
}

std::uint32_t parse_index(const JsonNode& node, std::size_t vertex_count) {
  return static_cast<std::uint32_t>(node.integer(0, static_cast<int>(vertex_count) - 1));
}

TriangleMesh parse_triangles(const JsonNode& object) {
  allow_object_keys(object, {"positions", "indices", "normals", "uvs", "crease_angle"});
  TriangleMesh m;
  m.name = "triangles";
  for (const JsonNode& p : object.at("positions").elements()) m.positions.push_back(p.vec3());
  const JsonNode indices = object.at("indices");
  for (const JsonNode& t : indices.elements()) {
    const auto corners = t.elements(3);
    m.triangles.push_back({parse_index(corners[0], m.positions.size()),
                           parse_index(corners[1], m.positions.size()),
                           parse_index(corners[2], m.positions.size())});
  }
  if (m.triangles.empty()) indices.fail("an object needs at least one triangle");
  if (const auto normals = object.find("normals")) {
    for (const JsonNode& n : normals->elements(m.positions.size())) {
      const Vec3 unit = unit_direction(n.vec3());
      if (unit == Vec3(0, 0, 0)) n.fail("normal is the zero vector");
      m.normals.push_back(unit);
    }
  }
  if (const auto uvs = object.find("uvs")) {
    for (const JsonNode& uv : uvs->elements(m.positions.size())) {
      const auto e = uv.elements(2);
      m.uvs.push_back({e[0].number(), e[1].number()});
    }
  }
  if (const std::size_t removed = remove_degenerate_triangles(m); removed > 0) {
    if (m.triangles.empty()) indices.fail("every triangle is degenerate");
    indices.warn("removed " + std::to_string(removed) + " degenerate triangle(s)");
  }
  const float crease = object.number_or("crease_angle", kDefaultCreaseAngleDegrees, kCreaseDegrees);
  if (m.normals.empty()) {
    apply_crease_normals(m, radians(crease));
  } else if (object.has("crease_angle")) {
    object.at("crease_angle").fail("crease_angle applies only when the normals are computed");
  }
  return m;
}

TriangleMesh parse_quad(const JsonNode& object) {
  allow_object_keys(object, {"corners", "center", "size", "normal"});
  if (const auto corners = object.find("corners")) {
    for (const char* key : {"center", "size", "normal"})
      if (object.has(key)) object.at(key).fail("give either corners or center/size/normal, not both");
    const auto c = corners->elements(4);
    TriangleMesh m = make_quad(c[0].vec3(), c[1].vec3(), c[2].vec3(), c[3].vec3());
    if (remove_degenerate_triangles(m) > 0) corners->fail("the corners make a degenerate quad");
    return m;
  }
  const Vec3 center = object.vec3_or("center", {0, 0, 0});
  Vec2 size{1, 1};
  if (const auto s = object.find("size")) {
    if (s->is_array()) {
      const auto e = s->elements(2);
      size = {e[0].number(kPositive), e[1].number(kPositive)};
    } else {
      size = Vec2(1, 1) * s->number(kPositive);
    }
  }
  Vec3 normal{0, 0, 1};
  if (const auto n = object.find("normal")) {
    normal = n->vec3();
    if (unit_direction(normal) == Vec3(0, 0, 0)) n->fail("normal is the zero vector");
  }
  return make_quad(center, size, normal);
}

TriangleMesh parse_box(const JsonNode& object) {
  allow_object_keys(object, {"min", "max"});
  const Vec3 lo = object.vec3_or("min", {-0.5f, -0.5f, -0.5f});
  const Vec3 hi = object.vec3_or("max", {0.5f, 0.5f, 0.5f});
  for (int i = 0; i < 3; ++i)
    if (!(lo[i] < hi[i]))
      (object.has("max") ? object.at("max") : object).fail("max must exceed min in every axis");
  return make_box(lo, hi);
}

TriangleMesh parse_sphere(const JsonNode& object) {
  allow_object_keys(object, {"center", "radius", "kind", "resolution"});
  const Vec3 center = object.vec3_or("center", {0, 0, 0});
  const float radius = object.number_or("radius", 1, kPositive);
  const bool ico = object.has("kind") && object.at("kind").choice({"uv", "ico"}) == 1;
  const auto resolution = object.find("resolution");
  if (ico) return make_ico_sphere(center, radius, resolution ? resolution->integer(0, 8) : 3);
  const int segments = resolution ? resolution->integer(3, 4096) : 32;
  return make_uv_sphere(center, radius, segments, std::max(2, segments / 2));
}

int parse_segments(const JsonNode& object) {
  const auto resolution = object.find("resolution");
  return resolution ? resolution->integer(3, 4096) : 32;
}

TriangleMesh parse_cylinder(const JsonNode& object, bool cone) {
  allow_object_keys(object, {"center", "radius", "height", "resolution", "caps"});
  const Vec3 center = object.vec3_or("center", {0, 0, 0});
  const float radius = object.number_or("radius", 1, kPositive);
  const float height = object.number_or("height", 2, kPositive);
  const bool caps = object.boolean_or("caps", true);
  return cone ? make_cone(center, radius, height, parse_segments(object), caps)
              : make_cylinder(center, radius, height, parse_segments(object), caps);
}

TriangleMesh parse_disk(const JsonNode& object) {
  allow_object_keys(object, {"center", "radius", "inner_radius", "normal", "resolution"});
  const Vec3 center = object.vec3_or("center", {0, 0, 0});
  const float radius = object.number_or("radius", 1, kPositive);
  const float inner = object.number_or("inner_radius", 0, kNonNegative);
  if (inner >= radius) object.at("inner_radius").fail("inner_radius must be less than radius");
  Vec3 normal{0, 0, 1};
  if (const auto n = object.find("normal")) {
    normal = n->vec3();
    if (unit_direction(normal) == Vec3(0, 0, 0)) n->fail("normal is the zero vector");
  }
  return make_disk(center, normal, radius, inner, parse_segments(object));
}

TriangleMesh parse_torus(const JsonNode& object) {
  allow_object_keys(object, {"center", "major_radius", "minor_radius", "resolution"});
  const Vec3 center = object.vec3_or("center", {0, 0, 0});
  const float major = object.number_or("major_radius", 1, kPositive);
  const float minor = object.number_or("minor_radius", 0.25f, kPositive);
  if (minor >= major)
    (object.has("minor_radius") ? object.at("minor_radius") : object.at("major_radius"))
        .fail("minor_radius must be less than major_radius");
  const int segments = parse_segments(object);
  return make_torus(center, major, minor, segments, std::max(3, segments / 2));
}

TriangleMesh parse_bezier(const JsonNode& object, const std::string& base_dir) {
  allow_object_keys(object, {"file", "resolution", "flip"});
  const JsonNode file = object.at("file");
  const std::filesystem::path name = file.string();
  const bool as_given = name.is_absolute() || base_dir.empty();
  const std::string path = as_given ? name.string() : (std::filesystem::path(base_dir) / name).string();
  const auto resolution = object.find("resolution");
  const int n = resolution ? resolution->integer(1, 256) : 8;
  const bool flip = object.boolean_or("flip", false);
  BezierPatches patches;
  try {
    object.report().read_file(path);
    patches = load_bezier_file(path);
  } catch (const SceneError& e) {
    file.fail(e.what());
  }
  // 2 n^2 triangles a patch, counted before any is made.
  const std::uint64_t triangles = std::uint64_t(patches.patches.size()) * 2 * std::uint64_t(n) * std::uint64_t(n);
  if (triangles > kMaxSceneFileTriangles)
    (resolution ? *resolution : object)
        .fail(std::to_string(patches.patches.size()) + " patches at resolution " + std::to_string(n) + " are " +
              std::to_string(triangles) + " triangles, more than a scene may have (" +
              std::to_string(kMaxSceneFileTriangles) + "); lower the resolution");
  TriangleMesh m = tessellate_bezier(patches, n, flip);
  m.name = name.stem().string();
  return m;
}

// The shape as drawn without "subdivide".
TriangleMesh parse_tessellated_shape(const JsonNode& object, const std::string& base_dir) {
  switch (object.at("shape").choice({"mesh", "triangles", "quad", "box", "sphere", "cylinder", "cone",
                                     "disk", "torus", "bezier", "polygons"})) {
    case 0: return parse_mesh_file(object, base_dir);
    case 1: return parse_triangles(object);
    case 2: return parse_quad(object);
    case 3: return parse_box(object);
    case 4: return parse_sphere(object);
    case 5: return parse_cylinder(object, false);
    case 6: return parse_cylinder(object, true);
    case 7: return parse_disk(object);
    case 8: return parse_torus(object);
    case 9: return parse_bezier(object, base_dir);
    default:
      allow_object_keys(object, {"positions", "faces", "crease_angle"});
      return parse_polygons(object);
  }
}

}  // namespace

TriangleMesh parse_shape(const JsonNode& object, const std::string& base_dir) {
  const auto subdivide = object.find("subdivide");
  if (subdivide && object.at("shape").string() == "mesh") {
    PolygonMesh cage;
    const TriangleMesh mesh = parse_mesh_file(object, base_dir, &cage);
    return parse_subdivision_surface(object, *subdivide, mesh, &cage);
  }
  TriangleMesh mesh = parse_tessellated_shape(object, base_dir);
  return subdivide ? parse_subdivision_surface(object, *subdivide, mesh) : mesh;
}

}  // namespace radiant
