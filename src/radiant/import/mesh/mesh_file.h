#pragma once
// Reading triangle meshes from files (OBJ, PLY, glTF, ... whatever assimp reads).

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "radiant/geometry/crease_normals.h"
#include "radiant/geometry/mesh.h"
#include "radiant/geometry/polygon_mesh.h"
#include "radiant/import/common/import_report.h"
#include "radiant/import/mesh/mtl_materials.h"

namespace radiant {

struct MeshFileOptions {
  // Faces of a mesh without normals that meet at more than this angle keep their own
  // normals (see apply_crease_normals); degrees.
  float crease_angle_degrees = kDefaultCreaseAngleDegrees;
  // Faceted normals everywhere, even where the file has its own.
  bool flat_normals = false;
  // Also keep the file's polygons as they are (quads stay quads) in LoadedMesh::cage: the
  // control cage of a subdivision surface.
  bool keep_polygons = false;
  // PLY: the colours are the faces' (ply_face_colors.h), not the vertices': each face's
  // corners take its colour, vertices shared by faces of different colours are split
  // (apply_face_colors). A file without face colours then has no colours.
  bool face_colors = false;
};

struct LoadedMesh {
  // All of the file's meshes merged, in the file's coordinates. face_material indexes
  // `materials` (the file's own, in the file's order).
  TriangleMesh mesh;
  std::vector<FileMaterial> materials;
  // Images the file carries inside it (glTF's buffers, GLB), encoded (PNG, JPEG), by the
  // names its materials use for them ("*0", and the image's own name where it has one).
  std::map<std::string, std::vector<unsigned char>> embedded_images;
  std::size_t degenerate_triangles_removed = 0;  // repeated corners or zero area
  std::size_t duplicate_triangles_removed = 0;   // the same three corner positions as an earlier one
  std::size_t non_triangles_skipped = 0;         // points and lines, which have no area to draw
  // With MeshFileOptions::keep_polygons: the faces before triangulation, placed like `mesh`,
  // corners closer than 1e-5 of the size welded (weld_polygons); no normals or materials.
  PolygonMesh cage;
};

// The largest file the mesh reader opens (the mesh, its MTL library, a glTF buffer): assimp
// reads a file whole before parsing it, and holds its parse beside it.
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t(1) << 30;

// Loads every mesh of the file into one TriangleMesh, node transforms applied. Vertex normals
// come from the file where it has them, else from apply_crease_normals(). Triangles that
// repeat another's three corners (in any order and winding) are dropped. The mesh is named
// after the file's stem. Throws SceneError naming the file if it is missing, unreadable,
// holds no triangles, or has a non-finite coordinate or emission, and naming the file it names
// (an MTL library, a glTF buffer) if that one is no regular file, is larger than
// kMaxMeshFileBytes or lies where `report`'s access forbids. With a report, every file read is
// recorded in it (ImportReport::read_file), and those named but missing make one warning.
LoadedMesh load_mesh_file(const std::string& path, const MeshFileOptions& options = {},
                          ImportReport* report = nullptr);

// A file held in memory: its name (whose extension gives the format) and its bytes.
struct MemoryFile {
  std::string name;
  std::string_view bytes;
};

// load_mesh_file() for bytes already in memory, with the same checks and post-processing:
// files[0] is the mesh and the others are files it may name (an OBJ's MTL library), matched by
// name without folder. Nothing is read from disk. Messages name files[0].name.
LoadedMesh load_mesh_memory(std::span<const MemoryFile> files, const MeshFileOptions& options = {});

// The removal counts as one warning line ("removed 2 degenerate and 1 duplicate triangle(s)"),
// or empty when nothing was removed.
std::string removal_summary(const LoadedMesh& loaded);

// load_mesh_file()'s mesh, with removal_summary() as a warning naming the file in `report`:
// for scene formats that place a mesh file as one of their shapes.
// With `cage` (and options.keep_polygons), also hands over LoadedMesh::cage.
TriangleMesh load_mesh_reporting_removals(const std::string& path, ImportReport& report,
                                          const MeshFileOptions& options = {}, PolygonMesh* cage = nullptr);

// Removes triangles whose three corner positions (as a set, bit for bit) equal an earlier
// triangle's; returns how many. Coplanar duplicates would z-fight and count twice as emitters.
std::size_t remove_duplicate_triangles(TriangleMesh& mesh);

}  // namespace radiant
