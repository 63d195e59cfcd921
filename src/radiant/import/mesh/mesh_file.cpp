#include "radiant/import/mesh/mesh_file.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "radiant/math/transform.h"
#include "radiant/import/common/excerpt.h"
#include "radiant/import/common/scene_text.h"
#include "radiant/import/mesh/assimp_material.h"
#include "radiant/import/mesh/gltf_extensions.h"
#include "radiant/import/mesh/memory_files_io.h"
#include "radiant/import/mesh/ply_face_colors.h"
#include "radiant/import/mesh/ply_header.h"
#include "radiant/scene/scene_error.h"
#include "radiant/geometry/face_colors.h"
#include "radiant/geometry/unit_direction.h"

namespace radiant {

namespace {

Transform to_transform(const aiMatrix4x4& a) {
  Mat4 m;
  const float rows[4][4] = {{a.a1, a.a2, a.a3, a.a4}, {a.b1, a.b2, a.b3, a.b4},
                            {a.c1, a.c2, a.c3, a.c4}, {a.d1, a.d2, a.d3, a.d4}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m.m[i][j] = rows[i][j];
  return Transform::from_matrix(m);
}

// The file's own vertex normals in file space, or none if it has none or any is unusable
// (one broken normal makes the rest suspect too).
std::vector<Vec3> file_normals(const aiMesh& in, const Transform& to_file) {
  std::vector<Vec3> normals;
  if (!in.HasNormals()) return normals;
  for (unsigned v = 0; v < in.mNumVertices; ++v) {
    const Vec3 n = to_file.normal({in.mNormals[v].x, in.mNormals[v].y, in.mNormals[v].z});
    const Vec3 unit = unit_direction(n);
    if (unit == Vec3(0, 0, 0)) return {};
    normals.push_back(unit);
  }
  return normals;
}

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// PLY and STL have no materials: assimp makes one up for them (unnamed, or its default).
bool format_has_materials(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  return ext != ".ply" && ext != ".stl";
}

bool is_gltf(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  return ext == ".gltf" || ext == ".glb";
}

// Vertex v of `in`, placed by the node transform; refuses non-finite coordinates.
Vec3 placed_vertex(const aiMesh& in, unsigned v, const Transform& to_file, const std::string& path) {
  const aiVector3D& p = in.mVertices[v];
  const Vec3 q{p.x, p.y, p.z};
  if (!is_finite(q))
    throw SceneError(path, "", "vertex " + std::to_string(v) + " of mesh '" + in.mName.C_Str() +
                                   "' has a non-finite coordinate");
  const Vec3 placed = to_file.point(q);
  if (!is_finite(placed))
    throw SceneError(path, "", "a node transform takes vertex " + std::to_string(v) + " of mesh '" +
                                   in.mName.C_Str() + "' beyond the float range");
  return placed;
}

// Calls f(mesh, to_file) for every mesh the node graph places, with its accumulated transform.
template <class F>
void for_each_placed_mesh(const aiScene& scene, const std::string& path, F&& f) {
  auto visit = [&](auto& self, const aiNode& node, const Transform& parent, int depth) -> void {
    // Deeper than any real file; a node graph that loops would otherwise exhaust the stack.
    if (depth > 1000) throw SceneError(path, "", "the node hierarchy is more than 1000 levels deep");
    const Transform to_file = parent * to_transform(node.mTransformation);
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      if (node.mMeshes[i] >= scene.mNumMeshes)
        throw SceneError(path, "", "a node names mesh " + std::to_string(node.mMeshes[i]) + " of " +
                                       std::to_string(scene.mNumMeshes));
      f(*scene.mMeshes[node.mMeshes[i]], to_file);
    }
    for (unsigned i = 0; i < node.mNumChildren; ++i) self(self, *node.mChildren[i], to_file, depth + 1);
  };
  try {
    visit(visit, *scene.mRootNode, Transform(), 0);
  } catch (const std::invalid_argument&) {  // from Transform::from_matrix
    throw SceneError(path, "", "a node transform is singular");
  }
}

struct MeshAssembler {
  const std::string& path;
  const MeshFileOptions& options;
  // With MeshFileOptions::face_colors: one colour per face of the (one) triangulated mesh.
  const std::vector<Rgb>& face_colors;
  LoadedMesh result;

  [[noreturn]] void fail(const std::string& what) const { throw SceneError(path, "", what); }

  // Appends one assimp mesh, placed by the accumulated node transform.
  void append(const aiMesh& in, const Transform& to_file) {
    TriangleMesh part;
    for (unsigned v = 0; v < in.mNumVertices; ++v) part.positions.push_back(placed_vertex(in, v, to_file, path));
    const bool flip = to_file.swaps_handedness();
    for (unsigned f = 0; f < in.mNumFaces; ++f) {
      const aiFace& face = in.mFaces[f];
      if (face.mNumIndices != 3) {
        ++result.non_triangles_skipped;
        continue;
      }
      std::array<std::uint32_t, 3> t{face.mIndices[0], face.mIndices[1], face.mIndices[2]};
      for (std::uint32_t i : t)
        if (i >= in.mNumVertices) fail("face " + std::to_string(f) + " of mesh '" + in.mName.C_Str() +
                                       "' names vertex " + std::to_string(i) + " of " + std::to_string(in.mNumVertices));
      if (flip) std::swap(t[1], t[2]);
      part.triangles.push_back(t);
    }
    if (in.HasTextureCoords(0))
      for (unsigned v = 0; v < in.mNumVertices; ++v)
        part.uvs.push_back({in.mTextureCoords[0][v].x, in.mTextureCoords[0][v].y});
    else
      has_all_uvs = false;
    // Vertex colours (PLY's red/green/blue, glTF's COLOR_0), clamped to reflectances; a
    // non-finite one makes the whole set unusable.
    if (!face_colors.empty()) {
      // Carried through the removals and normals below in face_material (still unused here:
      // the material index is set as the part joins the result) as the face's index.
      for (unsigned f = 0; f < in.mNumFaces; ++f)
        if (in.mFaces[f].mNumIndices == 3) part.face_material.push_back(f);
    } else if (in.HasVertexColors(0)) {
      for (unsigned v = 0; v < in.mNumVertices && has_all_colors; ++v) {
        const aiColor4D& c = in.mColors[0][v];
        const Rgb colour{c.r, c.g, c.b};
        if (!colour.is_finite()) has_all_colors = false;
        part.colors.push_back({std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f), std::clamp(c.b, 0.0f, 1.0f)});
      }
    } else {
      has_all_colors = false;
    }
    if (!has_all_colors) part.colors.clear();
    if (!options.flat_normals) part.normals = file_normals(in, to_file);
    result.degenerate_triangles_removed += remove_degenerate_triangles(part);
    if (part.triangles.empty()) return;
    if (options.flat_normals)
      apply_flat_normals(part);
    else if (part.normals.empty())
      apply_crease_normals(part, radians(options.crease_angle_degrees));
    if (!face_colors.empty()) {
      std::vector<Rgb> colours;
      for (const std::uint32_t f : part.face_material) colours.push_back(face_colors.at(f));
      part.face_material.clear();
      apply_face_colors(part, colours);
    }

    TriangleMesh& out = result.mesh;
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), part.positions.begin(), part.positions.end());
    out.normals.insert(out.normals.end(), part.normals.begin(), part.normals.end());
    out.uvs.insert(out.uvs.end(), part.uvs.begin(), part.uvs.end());
    out.colors.insert(out.colors.end(), part.colors.begin(), part.colors.end());
    for (auto t : part.triangles) {
      out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
      out.face_material.push_back(in.mMaterialIndex);
    }
  }

  bool has_all_uvs = true;
  bool has_all_colors = true;
};

}  // namespace

std::size_t remove_duplicate_triangles(TriangleMesh& mesh) {
  using Key = std::array<float, 9>;
  std::set<Key> seen;
  return keep_triangles_if(mesh, [&](const TriangleMesh& m, std::size_t f) {
    std::array<Vec3, 3> p = {m.vertex(f, 0), m.vertex(f, 1), m.vertex(f, 2)};
    std::sort(p.begin(), p.end(), [](Vec3 a, Vec3 b) {
      return a.x != b.x ? a.x < b.x : (a.y != b.y ? a.y < b.y : a.z < b.z);
    });
    Key key;
    for (int i = 0; i < 3; ++i) {
      // +0.0f turns -0 into 0, so the two zeros compare as one corner.
      key[3 * i] = p[i].x + 0.0f;
      key[3 * i + 1] = p[i].y + 0.0f;
      key[3 * i + 2] = p[i].z + 0.0f;
    }
    return seen.insert(key).second;
  });
}

TriangleMesh load_mesh_reporting_removals(const std::string& path, ImportReport& report, const MeshFileOptions& options,
                                          PolygonMesh* cage) {
  LoadedMesh loaded = load_mesh_file(path, options, &report);
  if (const std::string removed = removal_summary(loaded); !removed.empty()) report.warn(path, removed);
  if (cage) *cage = std::move(loaded.cage);
  return std::move(loaded.mesh);
}

std::string removal_summary(const LoadedMesh& loaded) {
  std::string parts;
  if (loaded.degenerate_triangles_removed > 0)
    parts = std::to_string(loaded.degenerate_triangles_removed) + " degenerate";
  if (loaded.duplicate_triangles_removed > 0)
    parts += (parts.empty() ? "" : " and ") + std::to_string(loaded.duplicate_triangles_removed) +
             " duplicate";
  return parts.empty() ? "" : "removed " + parts + " triangle(s)";
}

namespace {

// No aiProcess_GenNormals: missing normals are computed by angle weighting with a crease
// angle, which unlike assimp's area weighting does not depend on how polygons were split.
constexpr unsigned kImportSteps = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices;

// assimp's triangulation of a polygon is quadratic in its corners (one face of 40000 corners
// took 18 s, of 20 million for ever), and loading cannot be interrupted: the work, the sum of
// n^2 over the polygons, is bounded (a face of 16000 corners, about 3 s, or a million of 16).
constexpr double kMaxTriangulationWork = 2.56e8;

// assimp's readers do not all check faces (its PLY reader takes them as they come) and its
// post-processing then reads out of bounds on indices beyond the vertices, or aborts on an
// assertion for faces without any; so faces are checked between the two, and so is the work
// their triangulation will take.
void check_faces(const aiScene& scene, const std::string& path) {
  double work = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    if (mesh.mNumVertices > 0 && mesh.mVertices == nullptr)
      throw SceneError(path, "", "mesh '" + std::string(mesh.mName.C_Str()) + "' has no vertex positions");
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 0 || face.mIndices == nullptr)
        throw SceneError(path, "", "face " + std::to_string(f) + " of mesh '" + mesh.mName.C_Str() + "' has no vertices");
      for (unsigned c = 0; c < face.mNumIndices; ++c)
        if (face.mIndices[c] >= mesh.mNumVertices)
          throw SceneError(path, "", "face " + std::to_string(f) + " of mesh '" + mesh.mName.C_Str() +
                                         "' names vertex " + std::to_string(face.mIndices[c]) + " of " +
                                         std::to_string(mesh.mNumVertices));
      if (face.mNumIndices > 4) work += double(face.mNumIndices) * face.mNumIndices;
    }
    if (work > kMaxTriangulationWork)
      throw SceneError(path, "", "the polygons of mesh '" + excerpt(mesh.mName.C_Str()) +
                                     "' have too many corners to triangulate (the sum of their squares passes 2.56e8); split them");
  }
}

// The file's polygons before triangulation, placed by the node transforms (winding reversed
// where a transform mirrors) and welded; points and lines are skipped.
PolygonMesh collect_cage(const aiScene& scene, const std::string& path) {
  PolygonMesh cage;
  if (scene.mRootNode == nullptr) return cage;  // assemble() reports it
  for_each_placed_mesh(scene, path, [&](const aiMesh& in, const Transform& to_file) {
    const auto base = static_cast<std::uint32_t>(cage.positions.size());
    for (unsigned v = 0; v < in.mNumVertices; ++v) cage.positions.push_back(placed_vertex(in, v, to_file, path));
    const bool flip = to_file.swaps_handedness();
    for (unsigned f = 0; f < in.mNumFaces; ++f) {
      const aiFace& face = in.mFaces[f];
      const unsigned n = face.mNumIndices;
      if (n < 3) continue;
      for (unsigned c = 0; c < n; ++c) cage.indices.push_back(base + face.mIndices[flip ? n - 1 - c : c]);
      cage.face_sizes.push_back(n);
    }
  });
  cage.name = std::filesystem::path(path).stem().string();
  return weld_polygons(cage);
}

void check_options(const std::string& path, const MeshFileOptions& options) {
  if (!(options.crease_angle_degrees >= 0 && options.crease_angle_degrees <= 180))
    throw SceneError(path, "", "crease angle must be in [0, 180] degrees");
}

// PLY files by name or by content (assimp recognises them by either) are checked first (see
// ply_header.h). `head` holds the file's first bytes.
bool is_ply(const std::string& path, std::string_view head) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool ply_content = head.size() > 3 && head.substr(0, 3) == "ply" && std::isspace(static_cast<unsigned char>(head[3]));
  return ext == ".ply" || ply_content;
}

// Checks a PLY file (and returns its face colours where `face_colors` asks for them).
PlyFaceColors check_if_ply_file(const std::string& path, bool face_colors) {
  std::ifstream in(path, std::ios::binary);
  std::string head(kPlyHeaderLimit, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (!is_ply(path, head)) return {};
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const PlyLayout layout = check_ply_header(head, size, path);
  const auto from_body = [&] {
    in.clear();
    in.seekg(static_cast<std::streamoff>(layout.header_bytes));
    return [&in](char* buffer, std::size_t capacity) {
      in.read(buffer, static_cast<std::streamsize>(capacity));
      return static_cast<std::size_t>(in.gcount());
    };
  };
  // The face colour reader first: it is the stricter, and names the line of an ASCII file.
  PlyFaceColors colours = face_colors ? read_ply_face_colors(layout, size - layout.header_bytes, from_body(), path) : PlyFaceColors{};
  check_ply_body(layout, size - layout.header_bytes, from_body(), path);
  return colours;
}

PlyFaceColors check_if_ply_bytes(const std::string& path, std::string_view bytes, bool face_colors) {
  if (!is_ply(path, bytes.substr(0, kPlyHeaderLimit))) return {};
  const PlyLayout layout = check_ply_header(bytes.substr(0, kPlyHeaderLimit), bytes.size(), path);
  const auto from_body = [&] {
    return [body = bytes.substr(layout.header_bytes)](char* buffer, std::size_t capacity) mutable {
      const std::size_t n = std::min(capacity, body.size());
      std::memcpy(buffer, body.data(), n);
      body.remove_prefix(n);
      return n;
    };
  };
  const std::uint64_t body_bytes = bytes.size() - layout.header_bytes;
  PlyFaceColors colours = face_colors ? read_ply_face_colors(layout, body_bytes, from_body(), path) : PlyFaceColors{};
  check_ply_body(layout, body_bytes, from_body(), path);
  return colours;
}

// The colour of each face of the triangulated mesh from those of the file's faces: assimp's
// triangulation puts a polygon of n corners in n - 2 triangles in its place. The faces assimp
// read must be those the colour reader read, one for one (the same corners, in order), or a
// colour would go to the wrong face. Empty where the file has no face colours.
std::vector<Rgb> triangulated_face_colors(const aiScene& scene, const PlyFaceColors& file, const std::string& path) {
  const std::vector<Rgb>& colours = file.colors;
  if (colours.empty()) return {};
  if (scene.mNumMeshes != 1 || scene.mMeshes[0]->mNumFaces != colours.size())
    throw SceneError(path, "", "the file's " + std::to_string(colours.size()) + " face colours do not match the faces read");
  std::vector<Rgb> out;
  const aiMesh& mesh = *scene.mMeshes[0];
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    PlyFaceHash hash;
    for (unsigned c = 0; c < face.mNumIndices; ++c) hash.add(face.mIndices[c]);
    if (face.mNumIndices != file.corners[f] || hash.value() != file.hashes[f])
      throw SceneError(path, "", "face " + std::to_string(f) + ": the mesh reader read " + std::to_string(face.mNumIndices) +
                                     " corners where the face colour reader read " + std::to_string(file.corners[f]) +
                                     (face.mNumIndices == file.corners[f] ? " other ones" : "") +
                                     " (is the face's line malformed?)");
    out.insert(out.end(), face.mNumIndices - 2, colours[f]);
  }
  return out;
}

// What load_mesh_file and load_mesh_memory share once assimp has read the file at `path`.
LoadedMesh assemble(Assimp::Importer& importer, const aiScene* scene, const std::string& path,
                    const MeshFileOptions& options, const std::vector<Rgb>& face_colors) {
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw SceneError(path, "", std::string("cannot read mesh: ") + importer.GetErrorString());
  if (!face_colors.empty() && (scene->mNumMeshes != 1 || scene->mMeshes[0]->mNumFaces != face_colors.size()))
    throw SceneError(path, "", "the face colours do not match the triangulated faces");

  MeshAssembler assembler{path, options, face_colors, {}};
  for_each_placed_mesh(*scene, path, [&](const aiMesh& in, const Transform& to_file) { assembler.append(in, to_file); });
  LoadedMesh result = std::move(assembler.result);
  // uvs are kept only if every part of the file had them; a partial set would misalign.
  if (!assembler.has_all_uvs) result.mesh.uvs.clear();
  if (!assembler.has_all_colors) result.mesh.colors.clear();
  for (unsigned i = 0; i < scene->mNumTextures; ++i) {
    const aiTexture& t = *scene->mTextures[i];
    if (t.mHeight != 0 || t.pcData == nullptr) continue;  // uncompressed texels: not read (materials warn)
    const auto* bytes = reinterpret_cast<const unsigned char*>(t.pcData);
    std::vector<unsigned char> encoded(bytes, bytes + t.mWidth);
    if (t.mFilename.length > 0) result.embedded_images[t.mFilename.C_Str()] = encoded;
    result.embedded_images["*" + std::to_string(i)] = std::move(encoded);
  }
  result.mesh.name = std::filesystem::path(path).stem().string();
  const std::vector<float> strengths = is_gltf(path) ? gltf_emissive_strengths(path) : std::vector<float>();
  for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
    FileMaterial m = read_file_material(*scene->mMaterials[i], format_has_materials(path), is_gltf(path));
    if (i < strengths.size()) {
      if (strengths[i] < 0) throw SceneError(path, "", "material '" + m.name + "': emissiveStrength must be a finite number >= 0");
      m.emission = m.emission * strengths[i];
    }
    if (!m.emission.is_finite() || m.emission.min_component() < 0)
      throw SceneError(path, "", "material '" + m.name + "' has a negative or non-finite emission");
    result.materials.push_back(std::move(m));
  }
  if (result.materials.empty()) result.materials.push_back({});
  for (std::uint32_t& f : result.mesh.face_material)
    f = std::min<std::uint32_t>(f, static_cast<std::uint32_t>(result.materials.size() - 1));
  result.duplicate_triangles_removed = remove_duplicate_triangles(result.mesh);
  if (result.mesh.triangles.empty()) throw SceneError(path, "", "mesh file contains no triangles");
  return result;
}

// Takes the file at `path` as assimp read it (no post-processing), checks the faces, keeps the
// polygons as they are if asked (the cage), then triangulates and assembles.
LoadedMesh process_and_assemble(Assimp::Importer& importer, const aiScene* scene, const std::string& path,
                                const MeshFileOptions& options, const PlyFaceColors& file_face_colors) {
  PolygonMesh cage;
  std::vector<Rgb> face_colors;
  if (scene != nullptr) {
    check_faces(*scene, path);
    if (options.keep_polygons) cage = collect_cage(*scene, path);
    face_colors = triangulated_face_colors(*scene, file_face_colors, path);
    scene = importer.ApplyPostProcessing(kImportSteps);
  }
  LoadedMesh loaded = assemble(importer, scene, path, options, face_colors);
  loaded.cage = std::move(cage);
  return loaded;
}

}  // namespace

LoadedMesh load_mesh_file(const std::string& path, const MeshFileOptions& options, ImportReport* report) {
  if (report) report->read_file(path);  // refuses a path the access forbids, before opening it
  std::error_code ec;
  try {
    require_regular_file(path);  // a folder, a FIFO or /dev/zero is refused, not read for ever
  } catch (const std::runtime_error& e) {
    throw SceneError(path, "", std::string("cannot open mesh file: ") + e.what());
  }
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > kMaxMeshFileBytes)
    throw SceneError(path, "", "cannot open mesh file: " + too_large_for_mesh(size));
  check_options(path, options);
  const PlyFaceColors face_colors = check_if_ply_file(path, options.face_colors);
  Assimp::Importer importer;
  auto* io = new CheckedDiskIO(report ? report->access() : FileAccess{});
  importer.SetIOHandler(io);  // the importer owns and deletes it
  const aiScene* scene = importer.ReadFile(path, 0);
  if (!io->refusal().empty()) throw SceneError(path, "", "cannot open " + io->refusal());
  if (report) {
    for (const std::string& f : io->opened())
      if (f != path) report->read_file(f);  // the mesh itself is recorded already
    if (!io->missing().empty()) {
      std::string names;
      for (const std::string& f : io->missing()) names += (names.empty() ? "" : ", ") + f;
      report->warn(path, "names file(s) that do not exist, read without them: " + names);
    }
  }
  return process_and_assemble(importer, scene, path, options, face_colors);
}

LoadedMesh load_mesh_memory(std::span<const MemoryFile> files, const MeshFileOptions& options) {
  if (files.empty()) throw SceneError("(memory)", "", "no mesh file given");
  const std::string& path = files.front().name;
  check_options(path, options);
  const PlyFaceColors face_colors = check_if_ply_bytes(path, files.front().bytes, options.face_colors);
  Assimp::Importer importer;
  importer.SetIOHandler(new MemoryFilesIO(files));  // the importer owns and deletes it
  return process_and_assemble(importer, importer.ReadFile(path, 0), path, options, face_colors);
}

}  // namespace radiant
