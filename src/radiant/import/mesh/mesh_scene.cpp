#include "radiant/import/mesh/mesh_scene.h"

#include <cmath>
#include <cctype>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

#include "radiant/geometry/shapes.h"
#include "radiant/image/texture_image.h"
#include "radiant/material/textured_bsdf.h"
#include "radiant/import/common/emitters.h"
#include "radiant/import/mesh/gltf_materials.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

struct Box {
  Vec3 lo, hi;
  Vec3 centre() const { return (lo + hi) * 0.5f; }
  Vec3 half() const { return (hi - lo) * 0.5f; }
};

Box bounds(const std::vector<TriangleMesh>& meshes) {
  Box b{meshes.at(0).positions.at(0), meshes.at(0).positions.at(0)};
  for (const TriangleMesh& m : meshes)
    for (const Vec3& p : m.positions) {
      b.lo = min(b.lo, p);
      b.hi = max(b.hi, p);
    }
  return b;
}

// Whether the ray o + t d (t > 0) meets the triangle (Moller-Trumbore, both faces).
bool hits(Vec3 o, Vec3 d, Vec3 p0, Vec3 p1, Vec3 p2) {
  const Vec3 e1 = p1 - p0, e2 = p2 - p0, q = cross(d, e2);
  const float det = dot(e1, q);
  if (det == 0) return false;
  const float inv = 1 / det;
  const Vec3 s = o - p0;
  const float u = dot(s, q) * inv;
  if (u < 0 || u > 1) return false;
  const Vec3 r = cross(s, e1);
  const float v = dot(d, r) * inv;
  if (v < 0 || u + v > 1) return false;
  return dot(e2, r) * inv > 0;
}

// The direction of the three-quarter view, from the centre towards the camera.
const Vec3 kThreeQuarter = normalize(Vec3(0.4f, 0.35f, 1));

// Sets the camera (and, without emitters, the key light) of the scene around its meshes,
// looking at the centre from `towards_camera` (a unit vector).
void frame_from(Scene& scene, const Box& box, Vec3 towards_camera, bool add_light) {
  const Vec3 centre = box.centre();
  const float radius = std::max(length(box.half()), 1e-6f);
  // Far enough for the bounding sphere to fit the vertical field of view with a margin.
  const float distance = 1.1f * radius / std::sin(scene.camera.vfov / 2);
  scene.camera.position = centre + towards_camera * distance;
  scene.camera.look_at = centre;
  // Looking (nearly) straight up or down, +y cannot be up: -z is, so +z is down the image.
  if (std::abs(towards_camera.y) > 0.99f) scene.camera.up = Vec3(0, 0, -1);
  scene.camera.near = std::max(distance - 1.5f * radius, 1e-3f * distance);
  scene.camera.far = distance + 1.5f * radius;
  if (!add_light) return;
  // A key light up and to the left of the camera giving irradiance about 2 at the centre.
  const Vec3 key = scene.camera.position + Vec3(-0.5f, 0.6f, 0) * distance;
  scene.lights.emplace_back(PointLight{key, Rgb(2 * length_squared(key - centre)), std::nullopt, false});
}

// The unit normal of the plane every triangle lies in (within 1e-4 of the box's size), or
// nullopt where the meshes are not flat. Its sign is the emitters' front where there are
// emitters (an area light shines to the side its triangles wind towards), else towards the
// three-quarter view.
std::optional<Vec3> flat_normal(const std::vector<TriangleMesh>& meshes, const Box& box) {
  Vec3 largest(0, 0, 0), on_plane(0, 0, 0);
  for (const TriangleMesh& m : meshes)
    for (std::size_t f = 0; f < m.triangle_count(); ++f) {
      const Vec3 n = cross(m.vertex(f, 1) - m.vertex(f, 0), m.vertex(f, 2) - m.vertex(f, 0));
      if (length_squared(n) > length_squared(largest)) {
        largest = n;
        on_plane = m.vertex(f, 0);
      }
    }
  if (!(length_squared(largest) > 0)) return std::nullopt;
  // The area-weighted normal, each triangle turned to the largest one's side.
  Vec3 sum(0, 0, 0);
  for (const TriangleMesh& m : meshes)
    for (std::size_t f = 0; f < m.triangle_count(); ++f) {
      const Vec3 n = cross(m.vertex(f, 1) - m.vertex(f, 0), m.vertex(f, 2) - m.vertex(f, 0));
      sum = sum + (dot(n, largest) < 0 ? -n : n);
    }
  const Vec3 normal = normalize(sum);
  const float tolerance = 1e-4f * std::max(length(box.hi - box.lo), 1e-30f);
  for (const TriangleMesh& m : meshes)
    for (const Vec3& p : m.positions)
      if (!(std::abs(dot(p - on_plane, normal)) <= tolerance)) return std::nullopt;
  Vec3 front(0, 0, 0);
  for (const TriangleMesh& m : meshes)
    if (m.area_light >= 0)
      for (std::size_t f = 0; f < m.triangle_count(); ++f)
        front = front + cross(m.vertex(f, 1) - m.vertex(f, 0), m.vertex(f, 2) - m.vertex(f, 0));
  if (front == Vec3(0, 0, 0)) front = kThreeQuarter;
  return dot(front, normal) < 0 ? -normal : normal;
}

// Looks in along -side: the opening (the box's cross-section across `side`) fills the frame.
void frame_open_side(Scene& scene, const Box& box, Vec3 side) {
  const Vec3 half = box.half();
  const float depth = std::abs(dot(half, side));
  const float across = std::abs(side.x) > 0 ? half.z : half.x;
  const float extent = std::max(half.y, across);
  const float distance = 1.02f * extent / std::tan(scene.camera.vfov / 2);
  scene.camera.position = box.centre() + side * (depth + distance);
  scene.camera.look_at = box.centre();
  scene.camera.near = 0.5f * distance;
  scene.camera.far = distance + 2 * depth + length(half);
}

}  // namespace

std::optional<Vec3> open_side(const std::vector<TriangleMesh>& meshes) {
  const Box box = bounds(meshes);
  const Vec3 centre = box.centre(), half = box.half();
  const Vec3 sides[4] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}};
  std::optional<Vec3> best;
  int best_escaped = 0;
  constexpr int kGrid = 5;  // rays start on a kGrid x kGrid grid across the middle of the box
  for (const Vec3& side : sides) {
    const Vec3 across = std::abs(side.x) > 0 ? Vec3(0, 0, half.z) : Vec3(half.x, 0, 0);
    const Vec3 up{0, half.y, 0};
    int escaped = 0;
    for (int i = 0; i < kGrid; ++i)
      for (int j = 0; j < kGrid; ++j) {
        const float a = 0.8f * (2 * (float(i) + 0.5f) / kGrid - 1), b = 0.8f * (2 * (float(j) + 0.5f) / kGrid - 1);
        const Vec3 origin = centre + across * a + up * b;
        bool blocked = false;
        for (const TriangleMesh& m : meshes) {
          for (std::size_t f = 0; f < m.triangle_count() && !blocked; ++f)
            blocked = hits(origin, side, m.vertex(f, 0), m.vertex(f, 1), m.vertex(f, 2));
          if (blocked) break;
        }
        if (!blocked) ++escaped;
      }
    if (escaped > best_escaped) {
      best_escaped = escaped;
      best = side;
    }
  }
  if (2 * best_escaped < kGrid * kGrid) return std::nullopt;
  return best;
}

namespace {

// A file material's image textures, each file read once per decoding however many materials
// name it. An image that cannot be read is a warning, not an error: downloaded meshes often
// come without their images, and the material's constant values then stand in.
class FileTextures {
 public:
  FileTextures(const std::string& source, const std::map<std::string, std::vector<unsigned char>>& embedded, Scene& scene,
               ImportReport& report)
      : source_(source), embedded_(embedded), scene_(scene), report_(report) {}

  // The texture of `map` (an index into scene.textures), or -1, looked up with the map's
  // wrap and filter; `what` names the slot. A name the file embeds ("*0") is its embedded image.
  int get(const FileMaterial& fm, const FileMap& map, bool raw, Rgb scale, const char* what) {
    const std::string& file = map.file;
    if (file.empty()) return -1;
    const auto inside = embedded_.find(file);
    std::filesystem::path path = file;
    if (path.is_relative() && inside == embedded_.end()) path = std::filesystem::path(source_).parent_path() / path;
    auto& image = images_[path.string() + (raw ? "\n raw" : "\n srgb")];
    if (!image.tried) {
      image.tried = true;
      Film decoded;
      const std::string name = inside != embedded_.end() ? source_ + " (embedded image " + file + ")" : path.string();
      try {
        if (inside != embedded_.end()) {
          decoded = read_texture_image_memory(inside->second.data(), inside->second.size(), raw, name);
        } else {
          report_.read_file(path.string());
          decoded = read_texture_image(path.string(), raw);
        }
      } catch (const std::exception& e) {
        report_.warn(source_, "material '" + fm.name + "': " + what + " not used (" + e.what() + ")");
      }
      // An image that was read but cannot go to the texture cache (a full disk) is an error:
      // the machine, not the download, is at fault.
      if (decoded.width() > 0) {
        try {
          image.pyramid = std::make_shared<const MipMap>(std::move(decoded), name);
        } catch (const std::runtime_error& e) {
          throw SceneError(source_, "material \"" + fm.name + "\"", std::string(what) + ": " + e.what());
        }
      }
    }
    if (!image.pyramid) return -1;
    ImageTexture t;
    t.image = image.pyramid;
    t.scale = scale;
    t.wrap = map.wrap;
    t.filter = map.filter;
    scene_.textures.push_back(t);
    return static_cast<int>(scene_.textures.size() - 1);
  }

 private:
  struct Image {
    bool tried = false;
    std::shared_ptr<const MipMap> pyramid;
  };
  const std::string& source_;
  const std::map<std::string, std::vector<unsigned char>>& embedded_;
  Scene& scene_;
  ImportReport& report_;
  std::map<std::string, Image> images_;
};

bool is_gltf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".gltf" || ext == ".glb";
}

// glTF's metallicRoughnessTexture as the roughness and metallic slots: its green channel
// (linear) times roughnessFactor is the perceptual roughness the principled model takes, its
// blue channel times metallicFactor the metalness.
void attach_gltf_roughness(const FileMaterial& fm, Material& m, Scene& scene, FileTextures& files, ImportReport&) {
  if (fm.maps.metallic_roughness.empty()) return;
  const int rough = files.get(fm, fm.maps.metallic_roughness, true, Rgb(fm.pbr->roughness), "metallicRoughnessTexture");
  if (rough < 0) return;
  scene.textures.push_back(ChannelTexture{texture_node(scene.textures[std::size_t(rough)]), 1});
  m.maps.roughness = static_cast<int>(scene.textures.size() - 1);
  m.maps.roughness_map = RoughnessMap::kAlpha;  // the model squares it
  set_roughness(m.bsdf, texture_mean(scene.textures.back()).g);  // where one value is needed
  const int metal = files.get(fm, fm.maps.metallic_roughness, true, Rgb(fm.pbr->metallic), "metallicRoughnessTexture");
  scene.textures.push_back(ChannelTexture{texture_node(scene.textures[std::size_t(metal)]), 2});
  m.maps.metallic = static_cast<int>(scene.textures.size() - 1);
  set_metallic(m.bsdf, texture_mean(scene.textures.back()).b);
}

// Gives `m` the textures and maps of the file material (mtl_materials.h lists them).
void attach_file_maps(const FileMaterial& fm, Material& m, FileTextures& files) {
  TextureSlots& maps = m.maps;
  // glTF's baseColorTexture is times baseColorFactor (the material's clamped base colour);
  // MTL's map_Kd replaces Kd.
  const Rgb main_scale = fm.pbr ? reflectance_of(m.bsdf) : Rgb(1);
  maps.reflectance = has_reflectance(m.bsdf) ? files.get(fm, fm.maps.diffuse, false, main_scale, "map_Kd") : -1;
  if (has_specular(m.bsdf)) {
    maps.specular = files.get(fm, fm.maps.specular, false, fm.specular.is_black() ? Rgb(1) : fm.specular, "map_Ks");
    maps.exponent = files.get(fm, fm.maps.shininess, true, Rgb(fm.shininess), "map_Ns");
  }
  maps.bump = files.get(fm, fm.maps.bump, true, Rgb(1), "bump");
  maps.bump_scale = fm.maps.bump_multiplier;
  maps.normal = files.get(fm, fm.maps.normal, true, Rgb(1), "norm");
  maps.opacity = files.get(fm, fm.maps.opacity, true, Rgb(fm.dissolve), "map_d");
}

}  // namespace

Scene scene_around_mesh(LoadedMesh loaded, const std::string& source, ImportReport& report) {
  Scene scene;
  scene.source = source;
  const TriangleMesh& whole = loaded.mesh;

  // One output mesh per file material that some face uses, in the file's material order.
  std::map<std::uint32_t, std::vector<std::size_t>> faces_of;
  for (std::size_t f = 0; f < whole.triangle_count(); ++f)
    faces_of[whole.face_material.empty() ? 0 : whole.face_material[f]].push_back(f);
  bool grey_added = false;
  std::uint32_t grey = 0;
  FileTextures files(source, loaded.embedded_images, scene, report);
  for (const auto& [file_index, faces] : faces_of) {
    const FileMaterial& fm = loaded.materials.at(file_index);
    std::uint32_t material = 0;
    if (fm.from_file) {
      material = static_cast<std::uint32_t>(scene.materials.size());
      scene.materials.push_back(fm.pbr ? material_from_gltf(fm, source, report) : material_from_file(fm, source, report));
      for (const std::string& feature : fm.unsupported) report.count(feature);
      if (!whole.uvs.empty()) {
        attach_file_maps(fm, scene.materials.back(), files);
        if (fm.pbr) attach_gltf_roughness(fm, scene.materials.back(), scene, files, report);
      }
      if (fm.dissolve < 1 && scene.materials.back().maps.opacity < 0) {  // d without map_d
        scene.textures.push_back(ConstantTexture{Rgb(fm.dissolve)});
        scene.materials.back().maps.opacity = static_cast<int>(scene.textures.size() - 1);
      }
      // glTF's COLOR_0 multiplies the base colour (baseColorFactor, times baseColorTexture);
      // vertex colours stand for the main colour, times its texture, so without a texture
      // the factor becomes a constant one. OBJ's rare vertex colours are ignored where an
      // MTL gives the material, as Blender does.
      Material& made = scene.materials.back();
      made.maps.vertex_colors = !whole.colors.empty() && is_gltf(source);
      if (made.maps.vertex_colors && made.maps.reflectance < 0 && has_reflectance(made.bsdf) &&
          reflectance_of(made.bsdf) != Rgb(1)) {
        scene.textures.push_back(ConstantTexture{reflectance_of(made.bsdf)});
        made.maps.reflectance = static_cast<int>(scene.textures.size() - 1);
      }
    } else {
      if (!grey_added) {
        // Without materials (PLY, STL, a bare OBJ) the vertex colours, where the file has
        // them, are the colour: scanned and painted meshes look as their viewers show them.
        grey = static_cast<std::uint32_t>(scene.materials.size());
        Material fallback{"default", Lambert{Rgb(0.8f)}, true};
        fallback.maps.vertex_colors = !whole.colors.empty();
        scene.materials.push_back(fallback);
        grey_added = true;
      }
      material = grey;
    }
    TriangleMesh part;
    part.name = faces_of.size() == 1 ? whole.name : whole.name + "/" + (fm.name.empty() ? "default" : fm.name);
    std::vector<std::uint32_t> new_index(whole.positions.size(), UINT32_MAX);
    for (std::size_t f : faces) {
      std::array<std::uint32_t, 3> t{};
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t old = whole.triangles[f][c];
        if (new_index[old] == UINT32_MAX) {
          new_index[old] = static_cast<std::uint32_t>(part.positions.size());
          part.positions.push_back(whole.positions[old]);
          part.normals.push_back(whole.normals[old]);
          if (!whole.uvs.empty()) part.uvs.push_back(whole.uvs[old]);
          if (!whole.colors.empty()) part.colors.push_back(whole.colors[old]);
        }
        t[c] = new_index[old];
      }
      part.triangles.push_back(t);
    }
    assign_material(part, material);
    if (fm.from_file) {
      // map_Ke multiplies Ke (1 where the material gives none): the texture is copied into
      // the light, which looks it up at the emitting points.
      Emission emission{.radiance = fm.emission};
      if (const int t = whole.uvs.empty() ? -1 : files.get(fm, fm.maps.emission, false, Rgb(1), "map_Ke"); t >= 0) {
        emission.texture = std::make_shared<const Texture>(scene.textures[std::size_t(t)]);
        if (emission.radiance.is_black()) emission.radiance = Rgb(1);
      }
      try {
        attach_area_light(part, static_cast<int>(scene.meshes.size()), emission, scene.lights);
      } catch (const std::invalid_argument& e) {
        throw SceneError(source, "material \"" + fm.name + "\"", e.what());
      }
    }
    scene.meshes.push_back(std::move(part));
  }

  const bool has_emitters = !scene.lights.empty();
  const Box box = bounds(scene.meshes);
  // The framing below squares the box's size; beyond about 1e19 that leaves the float range.
  if (!std::isfinite(length_squared(box.hi - box.lo)))
    throw SceneError(source, "", "the mesh is too large to frame in single precision (extent beyond 1e19)");
  scene.camera.vfov = radians(40);
  // A flat scene (a panel, a sign) is seen face on from its emitters' front, where a level or
  // three-quarter view could meet it edge on and see nothing; without emitters the
  // three-quarter view stays unless it is within about 10 degrees of the plane.
  const std::optional<Vec3> flat = flat_normal(scene.meshes, box);
  if (flat && (has_emitters || std::abs(dot(*flat, kThreeQuarter)) < 0.17f)) {
    frame_from(scene, box, *flat, !has_emitters);
  } else if (const auto side = has_emitters ? open_side(scene.meshes) : std::nullopt) {
    frame_open_side(scene, box, *side);
  } else {
    frame_from(scene, box, kThreeQuarter, !has_emitters);
  }
  scene.settings.ambient = Rgb(has_emitters ? 0.0f : 0.05f);
  fit_lights_to_scene(scene.lights, bounds_of(scene.meshes));
  report.summarize(source, "material features not supported (ignored or approximated)");
  return scene;
}

}  // namespace radiant
