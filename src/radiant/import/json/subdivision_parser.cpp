#include "radiant/import/json/subdivision_parser.h"

#include <stdexcept>

#include "radiant/geometry/crease_normals.h"
#include "radiant/geometry/subdivision.h"

namespace radiant {

PolygonMesh parse_polygon_mesh(const JsonNode& object) {
  PolygonMesh m;
  m.name = "polygons";
  for (const JsonNode& p : object.at("positions").elements()) m.positions.push_back(p.vec3());
  const JsonNode faces = object.at("faces");
  for (const JsonNode& face : faces.elements()) {
    const auto corners = face.elements();
    if (corners.size() < 3) face.fail("a face needs at least 3 corners");
    const std::size_t first = m.indices.size();
    for (const JsonNode& c : corners) {
      if (m.positions.empty()) c.fail("there are no positions to index");
      const auto v = static_cast<std::uint32_t>(c.integer(0, static_cast<int>(m.positions.size()) - 1));
      for (std::size_t j = first; j < m.indices.size(); ++j)
        if (m.indices[j] == v) c.fail("the face repeats vertex " + std::to_string(v));
      m.indices.push_back(v);
    }
    m.face_sizes.push_back(static_cast<std::uint32_t>(corners.size()));
  }
  if (m.face_sizes.empty()) faces.fail("an object needs at least one face");
  return m;
}

TriangleMesh parse_polygons(const JsonNode& object) {
  TriangleMesh m = triangulate(parse_polygon_mesh(object));
  if (const std::size_t removed = remove_degenerate_triangles(m); removed > 0) {
    const JsonNode faces = object.at("faces");
    if (m.triangles.empty()) faces.fail("every face is degenerate");
    faces.warn("removed " + std::to_string(removed) + " degenerate triangle(s)");
  }
  apply_crease_normals(m, radians(object.number_or("crease_angle", kDefaultCreaseAngleDegrees, {0, 180})));
  return m;
}

namespace {

SubdivisionOptions parse_subdivision_options(const JsonNode& node) {
  node.allow_only({"scheme", "levels", "boundary", "crease_angle", "limit", "creases"});
  SubdivisionOptions o;
  if (const auto scheme = node.find("scheme"))
    o.scheme = scheme->choice({"catmull-clark", "loop"}) == 0 ? SubdivisionScheme::catmull_clark
                                                                 : SubdivisionScheme::loop;
  if (const auto levels = node.find("levels")) o.levels = levels->integer(0, kMaxSubdivisionLevel);
  if (const auto boundary = node.find("boundary"))
    o.boundary = boundary->choice({"edge-and-corner", "edge-only"}) == 0
                     ? SubdivisionBoundary::edge_and_corner
                     : SubdivisionBoundary::edge_only;
  o.crease_angle = radians(node.number_or("crease_angle", 180, {0, 180}));
  o.limit_positions = node.boolean_or("limit", true);
  return o;
}

// The quad a "quad" object tessellates to: its two triangles (0 1 2) and (0 2 3), as
// make_quad() builds them, joined again.
PolygonMesh quad_cage(const TriangleMesh& t) {
  PolygonMesh m = polygons_from_triangles(t);
  const bool two_halves = t.positions.size() == 4 && t.triangles.size() == 2 &&
                          t.triangles[0] == std::array<std::uint32_t, 3>{0, 1, 2} &&
                          t.triangles[1] == std::array<std::uint32_t, 3>{0, 2, 3};
  if (!two_halves) return m;
  m.positions = t.positions;
  m.indices = {0, 1, 2, 3};
  m.face_sizes = {4};
  return m;
}

}  // namespace

TriangleMesh parse_subdivision_surface(const JsonNode& object, const JsonNode& node,
                                       const TriangleMesh& tessellated, const PolygonMesh* file_cage) {
  for (const char* key : {"normals", "crease_angle", "flat_normals", "uvs"})
    if (object.has(key))
      object.at(key).fail(std::string(key) +
                          " does not apply to a subdivision surface (it has the limit surface's "
                          "normals and no uvs; subdivide.crease_angle makes sharp edges)");
  const SubdivisionOptions options = parse_subdivision_options(node);
  const std::string shape = object.at("shape").string();
  PolygonMesh cage;
  if (file_cage) {
    cage = *file_cage;
  } else if (shape == "polygons") {
    cage = parse_polygon_mesh(object);
  } else if (shape == "box") {  // already checked by the box's own parser
    cage = make_polygon_box(object.vec3_or("min", {-0.5f, -0.5f, -0.5f}),
                            object.vec3_or("max", {0.5f, 0.5f, 0.5f}));
  } else if (shape == "quad") {
    cage = quad_cage(tessellated);
  } else {
    cage = polygons_from_triangles(tessellated);
  }
  cage.name = tessellated.name;
  if (const auto creases = node.find("creases")) {
    if (shape != "polygons") creases->fail("creases name cage vertices, so they need a \"polygons\" shape");
    const int last = static_cast<int>(cage.positions.size()) - 1;
    for (const JsonNode& c : creases->elements()) {
      const auto e = c.elements(3);
      cage.creases.push_back({static_cast<std::uint32_t>(e[0].integer(0, last)),
                              static_cast<std::uint32_t>(e[1].integer(0, last)), e[2].number(kNonNegative)});
    }
  }
  if (subdivided_face_count(cage, options.scheme, options.levels) > kMaxSubdividedFaces)
    (node.has("levels") ? node.at("levels") : node).fail(std::to_string(options.levels) + " levels would make more than " +
                                std::to_string(kMaxSubdividedFaces) + " faces from " +
                                std::to_string(cage.face_count()) + "; use fewer");
  try {
    return subdivide(cage, options);
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
}

}  // namespace radiant
