// Mitsuba shape plugins -> world-space TriangleMeshes: obj and ply files, and the analytic
// shapes tessellated (rectangle [-1,1]^2 at z = 0 facing +z, cube [-1,1]^3, sphere, disk,
// open cylinder). A shape's nested or referenced area emitter makes it an area light.

#include <filesystem>
#include <map>
#include <memory>

#include "radiant/geometry/shapes.h"
#include "radiant/import/common/bake.h"
#include "radiant/import/common/emitters.h"
#include "radiant/import/mesh/mesh_file.h"
#include "radiant/import/mitsuba/context.h"
#include "radiant/import/mitsuba/textures.h"
#include "radiant/import/mitsuba/transform.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

// Tessellation of the curved analytic shapes: fine enough that silhouettes look round at
// film resolutions and areas are within 0.2% of the exact ones.
constexpr int kSphereSegments = 96, kSphereRings = 48;
constexpr int kDiskSegments = 96;

TriangleMesh mesh_file(const MitsubaElement& shape, MitsubaContext& ctx) {
  const std::string name = string_parameter(shape, "filename", "");
  const MitsubaElement* file = find_parameter(shape, "filename");
  if (!file) shape.fail("missing parameter \"filename\"");
  MeshFileOptions options;
  options.flat_normals = boolean_parameter(shape, "face_normals", false);
  // Mitsuba reads a PLY's face colours as the "face_color" attribute; Radiant's meshes carry
  // them as vertex colours, split where faces of different colours meet.
  const bool face_colors = uses_mesh_attribute(shape, "face_color", ctx);
  options.face_colors = face_colors && shape.type() == "ply";
  // Mitsuba turns the files' v over by default (OBJ's v runs up, its bitmaps' down).
  const bool flip = boolean_parameter(shape, "flip_tex_coords", true);
  const std::string path = ctx.resolve_path(name, *file);
  try {
    TriangleMesh mesh = load_mesh_reporting_removals(path, ctx.report, options);
    if (face_colors && (!options.face_colors || mesh.colors.empty())) ctx.report.count(plugin_name(shape) + ": 'face_color' of a file without face colours");
    if (flip)
      for (Vec2& uv : mesh.uvs) uv.y = 1 - uv.y;
    return mesh;
  } catch (const SceneError& e) {
    file->fail(e.what());
  }
}

// Mitsuba's cylinder: open, radius r, from p0 to p1. Radiant's runs along y from -h/2 to h/2;
// it is turned onto the axis by a frame whose y column is p1 - p0.
TriangleMesh cylinder(const MitsubaElement& shape, Transform& local) {
  const Vec3 p0 = vector_parameter(shape, "p0").value_or(Vec3{0, 0, 0});
  const Vec3 p1 = vector_parameter(shape, "p1").value_or(Vec3{0, 0, 1});
  const float radius = float_parameter(shape, "radius", 1);
  if (!(radius > 0)) shape.fail("radius must be > 0");
  const Vec3 axis = p1 - p0;
  if (!(length_squared(axis) > 0)) shape.fail("p0 equals p1");
  const Vec3 d = normalize(axis);
  const Vec3 helper = std::abs(d.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalize(cross(d, helper)), w = cross(u, d);  // (u, d, w) right-handed
  const Vec3 center = 0.5f * (p0 + p1);
  Mat4 m;
  const Vec3 columns[4] = {u * radius, axis, w * radius, center};
  for (int c = 0; c < 4; ++c) {
    m.m[0][c] = columns[c].x;
    m.m[1][c] = columns[c].y;
    m.m[2][c] = columns[c].z;
  }
  Mat4 inverse;
  if (!m.inverse(inverse)) shape.fail("the cylinder is degenerate");
  local = Transform(m, inverse);
  return make_cylinder({0, 0, 0}, 1, 1, kSphereSegments, false);
}

TriangleMesh sphere(const MitsubaElement& shape, MitsubaContext&, Transform&, bool& is_sphere) {
  const Vec3 center = vector_parameter(shape, "center").value_or(Vec3{0, 0, 0});
  const float radius = float_parameter(shape, "radius", 1);
  if (!(radius > 0)) shape.fail("radius must be > 0");
  is_sphere = true;
  // Mitsuba's parametrisation: z up, u = phi / 2 pi from +x toward +y, v = theta / pi from +z.
  // Radiant's uv sphere has y up and v = 1 - theta / pi: (x, y, z) -> (x, -z, y) turns it.
  TriangleMesh m = make_uv_sphere({0, 0, 0}, radius, kSphereSegments, kSphereRings);
  for (Vec3& p : m.positions) p = center + Vec3{p.x, -p.z, p.y};
  for (Vec3& n : m.normals) n = {n.x, -n.z, n.y};
  for (Vec2& uv : m.uvs) uv.y = 1 - uv.y;
  return m;
}

// Every shape plugin Radiant reads, by type: the geometry in the shape's own space; `local`
// gets any placement the parameters imply (before to_world).
using ShapePlugin = TriangleMesh (*)(const MitsubaElement& shape, MitsubaContext& ctx, Transform& local, bool& is_sphere);
const std::map<std::string, ShapePlugin, std::less<>>& shape_plugins() {
  static const std::map<std::string, ShapePlugin, std::less<>> table = {
      {"obj", [](const MitsubaElement& s, MitsubaContext& ctx, Transform&, bool&) { return mesh_file(s, ctx); }},
      {"ply", [](const MitsubaElement& s, MitsubaContext& ctx, Transform&, bool&) { return mesh_file(s, ctx); }},
      {"rectangle",
       [](const MitsubaElement&, MitsubaContext&, Transform&, bool&) { return make_quad({0, 0, 0}, {2, 2}, {0, 0, 1}); }},
      {"cube", [](const MitsubaElement&, MitsubaContext&, Transform&, bool&) { return make_box({-1, -1, -1}, {1, 1, 1}); }},
      {"disk", [](const MitsubaElement&, MitsubaContext&, Transform&, bool&) { return make_disk(1, 0, kDiskSegments); }},
      {"cylinder", [](const MitsubaElement& s, MitsubaContext&, Transform& local, bool&) { return cylinder(s, local); }},
      {"sphere", sphere},
  };
  return table;
}

// The shape's geometry; unsupported shapes are noted and give an empty mesh.
TriangleMesh geometry(const MitsubaElement& shape, MitsubaContext& ctx, Transform& local, bool& is_sphere) {
  if (const auto it = shape_plugins().find(shape.type()); it != shape_plugins().end())
    return it->second(shape, ctx, local, is_sphere);
  ctx.report.count(plugin_name(shape) + " (skipped)");
  for (const MitsubaElement& c : shape.children) c.used = true;
  return {};
}

// The centre of a tessellated sphere shape in world space.
Vec3 sphere_center(const MitsubaElement& shape, const Transform& to_world) {
  return to_world.point(vector_parameter(shape, "center").value_or(Vec3{0, 0, 0}));
}

// The shape's bsdf and emitter children (nested or by reference).
struct Attachments {
  const MitsubaElement* bsdf = nullptr;
  const MitsubaElement* emitter = nullptr;
};

Attachments attachments(const MitsubaElement& shape, MitsubaContext& ctx) {
  Attachments a;
  for (const MitsubaElement& c : shape.children) {
    if (c.tag != "bsdf" && c.tag != "emitter" && c.tag != "ref") continue;
    const MitsubaElement& target = ctx.resolve(c);
    const MitsubaElement*& slot = target.tag == "bsdf" ? a.bsdf : target.tag == "emitter" ? a.emitter : a.bsdf;
    if (target.tag != "bsdf" && target.tag != "emitter") continue;  // left unused: noted
    c.used = true;
    if (slot) {
      ctx.report.count(plugin_name(shape) + ": a second " + target.tag + " (the first is used)");
      continue;
    }
    slot = &target;
  }
  return a;
}

void attach_emitter(const MitsubaElement& emitter, const MitsubaElement& shape, TriangleMesh& mesh,
                    const std::optional<EmitterSphere>& sphere, MitsubaContext& ctx) {
  emitter.used = true;
  if (emitter.type() != "area") {
    ctx.report.count("emitter '" + emitter.type() + "' inside a shape (ignored)");
    for (const MitsubaElement& c : emitter.children) c.used = true;
    return;
  }
  // A textured radiance (a bitmap or checkerboard) is looked up at the emitting points.
  std::shared_ptr<const Texture> texture;
  Rgb radiance(1);
  const MitsubaElement* given = find_parameter(emitter, "radiance");
  if (given && (given->tag == "texture" || given->tag == "ref")) {
    if (const int t = texture_slot(emitter, "radiance", ctx); t >= 0)
      texture = std::make_shared<const Texture>(ctx.scene.textures[std::size_t(t)]);
  } else {
    radiance = color_parameter(emitter, "radiance", Rgb(1), ColorKind::kUnbounded, ctx.report);
  }
  note_unused(emitter, ctx.report);
  try {
    attach_area_light(mesh, static_cast<int>(ctx.scene.meshes.size()), {radiance, false, sphere, texture}, ctx.scene.lights);
  } catch (const std::invalid_argument& e) {
    shape.fail(e.what());
  }
}

}  // namespace

namespace {

constexpr int kMaxInstancedShapes = 100000;

// <shape type="instance"> with a <ref> to a shapegroup: the group's shapes, each placed by its
// own to_world and then the instance's.
void add_instance(const MitsubaElement& instance, MitsubaContext& ctx) {
  if (ctx.instance) instance.fail("an instance inside a shapegroup");
  const MitsubaElement* group = nullptr;
  for (const MitsubaElement& c : instance.children) {
    if (c.tag != "ref" && c.tag != "shape") continue;
    const MitsubaElement& target = ctx.resolve(c);
    if (target.tag != "shape" || target.type() != "shapegroup") c.fail("an instance needs a shapegroup");
    if (group) c.fail("an instance takes one shapegroup");
    c.used = true;
    group = &target;
  }
  if (!group) instance.fail("an instance needs a <ref> to a shapegroup");
  group->used = true;
  ctx.instance = mitsuba_to_world(instance).value_or(Transform{});
  for (const MitsubaElement& member : group->children) {
    if (member.tag != "shape") continue;
    member.used = true;
    if (++ctx.instances > kMaxInstancedShapes) member.fail("more than 100000 instanced shapes");
    add_mitsuba_shape(member, ctx);
  }
  ctx.instance.reset();
  note_unused(instance, ctx.report);
}

}  // namespace

void add_mitsuba_shape(const MitsubaElement& shape, MitsubaContext& ctx) {
  shape.used = true;
  if (shape.type() == "instance") return add_instance(shape, ctx);
  if (shape.type() == "shapegroup") {
    if (ctx.instance) shape.fail("a shapegroup inside a shapegroup");
    // Drawn only through instances; its shapes are checked there.
    for (const MitsubaElement& c : shape.children) c.used = c.used || c.tag == "shape";
    note_unused(shape, ctx.report);
    return;
  }
  Transform local;
  bool is_sphere = false;
  TriangleMesh mesh = geometry(shape, ctx, local, is_sphere);
  if (mesh.triangles.empty()) return;
  const Transform to_world = ctx.placement(shape) * local;
  if (boolean_parameter(shape, "flip_normals", false)) flip(mesh);
  if (!bake(mesh, to_world)) shape.fail("the transform takes a vertex beyond the float range");
  const std::string id = shape.attribute_or("id", "");
  if (!id.empty()) mesh.name = id;
  if (mesh.name.empty()) mesh.name = shape.type();

  const Attachments a = attachments(shape, ctx);
  assign_material(mesh, a.bsdf ? mitsuba_material(*a.bsdf, ctx) : mitsuba_default_material(ctx));
  if (a.emitter) {
    const auto sphere = is_sphere ? exact_sphere(mesh, sphere_center(shape, ctx.placement(shape))) : std::nullopt;
    attach_emitter(*a.emitter, shape, mesh, sphere, ctx);
  }
  note_unused(shape, ctx.report);
  ctx.scene.meshes.push_back(std::move(mesh));
}

}  // namespace radiant
