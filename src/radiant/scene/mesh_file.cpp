#include "radiant/scene/mesh_file.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>

#include "radiant/math/transform.h"
#include "radiant/scene/scene_error.h"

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
    if (!is_finite(n) || length_squared(n) == 0) return {};
    normals.push_back(normalize(n));
  }
  return normals;
}

struct MeshAssembler {
  const std::string& path;
  const aiScene& scene;
  LoadedMesh result;

  [[noreturn]] void fail(const std::string& what) const { throw SceneError(path, "", what); }

  // Appends one assimp mesh, placed by the accumulated node transform.
  void append(const aiMesh& in, const Transform& to_file) {
    TriangleMesh& out = result.mesh;
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    std::vector<Vec3> positions;
    for (unsigned v = 0; v < in.mNumVertices; ++v) {
      const aiVector3D& p = in.mVertices[v];
      const Vec3 q{p.x, p.y, p.z};
      if (!is_finite(q)) fail("vertex " + std::to_string(v) + " of mesh '" + in.mName.C_Str() +
                              "' has a non-finite coordinate");
      positions.push_back(to_file.point(q));
    }
    const bool flip = to_file.swaps_handedness();
    std::vector<std::array<std::uint32_t, 3>> triangles;
    for (unsigned f = 0; f < in.mNumFaces; ++f) {
      const aiFace& face = in.mFaces[f];
      if (face.mNumIndices != 3) {
        ++result.non_triangles_skipped;
        continue;
      }
      std::array<std::uint32_t, 3> t{face.mIndices[0], face.mIndices[1], face.mIndices[2]};
      if (flip) std::swap(t[1], t[2]);
      triangles.push_back(t);
    }

    std::vector<Vec3> normals = file_normals(in, to_file);
    if (normals.empty()) normals = angle_weighted_normals(positions, triangles);

    for (unsigned v = 0; v < in.mNumVertices; ++v) {
      out.positions.push_back(positions[v]);
      out.normals.push_back(normals[v]);
    }
    if (in.HasTextureCoords(0))
      for (unsigned v = 0; v < in.mNumVertices; ++v)
        out.uvs.push_back({in.mTextureCoords[0][v].x, in.mTextureCoords[0][v].y});
    for (auto t : triangles) out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }

  void visit(const aiNode& node, const Transform& parent) {
    const Transform to_file = parent * to_transform(node.mTransformation);
    for (unsigned i = 0; i < node.mNumMeshes; ++i) append(*scene.mMeshes[node.mMeshes[i]], to_file);
    for (unsigned i = 0; i < node.mNumChildren; ++i) visit(*node.mChildren[i], to_file);
  }
};

// uvs are kept only if every part of the file had them; a partial set would misalign.
void drop_partial_uvs(TriangleMesh& m) {
  if (m.uvs.size() != m.positions.size()) m.uvs.clear();
}

}  // namespace

LoadedMesh load_mesh_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw SceneError(path, "", "mesh file not found");

  Assimp::Importer importer;
  // No aiProcess_GenNormals: missing normals are computed by angle weighting, which unlike
  // assimp's area weighting does not depend on how polygons were split into triangles.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw SceneError(path, "", std::string("cannot read mesh: ") + importer.GetErrorString());

  MeshAssembler assembler{path, *scene, {}};
  try {
    assembler.visit(*scene->mRootNode, Transform());
  } catch (const std::invalid_argument&) {  // from Transform::from_matrix
    throw SceneError(path, "", "a node transform is singular");
  }
  LoadedMesh result = std::move(assembler.result);
  drop_partial_uvs(result.mesh);
  result.mesh.name = std::filesystem::path(path).stem().string();
  result.degenerate_triangles_removed = remove_degenerate_triangles(result.mesh);
  if (result.mesh.triangles.empty()) throw SceneError(path, "", "mesh file contains no triangles");
  return result;
}

}  // namespace radiant
