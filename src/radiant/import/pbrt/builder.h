#pragma once
// The pbrt-v4 scene builder: it walks the token stream directive by directive, keeps pbrt's
// graphics state (transform, orientation, material, area light, attribute stack, named
// coordinate systems, materials and object instances) and builds a Radiant Scene through the
// common import layer (bake, emitters, ImportReport). Each directive is one member function,
// found through a table (builder.cpp); they are grouped by what they set up:
//   builder_arguments.cpp   strings, numbers and "type name" parameter lists
//   builder_transforms.cpp  Translate, Rotate, LookAt, CoordinateSystem, ...
//   builder_options.cpp     Camera, Film, Sampler, Integrator, ... (before WorldBegin)
//   builder_world.cpp       attributes, materials, lights, shapes, objects, media
// Internal to the pbrt importer; import_pbrt() (importer.h) is its entry point.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "radiant/import/common/emitters.h"
#include "radiant/import/common/import_report.h"
#include "radiant/import/pbrt/textures.h"
#include "radiant/import/pbrt/importer.h"
#include "radiant/import/pbrt/lights.h"
#include "radiant/import/pbrt/params.h"
#include "radiant/import/pbrt/token_stream.h"
#include "radiant/math/transform.h"

namespace radiant::pbrt {

[[noreturn]] void fail(const PbrtPlace& place, const std::string& what);
// A token as a message quotes it: "'Shape'", "string \"a\"", "number 1.5".
std::string describe(const PbrtToken& t);

struct GraphicsState {
  Transform ctm;
  bool reverse_orientation = false;
  int material = -1;  // index into Scene::materials; -1: pbrt's default, made on first use
  std::optional<PbrtEmission> emission;
};

// An object definition (ObjectBegin/End): its meshes in the definition's world space.
struct ObjectDefinition {
  std::vector<TriangleMesh> meshes;
};

class Builder {
 public:
  Builder(const std::string& text, const std::string& source_name, const std::string& base_dir,
          const FileAccess& access)
      : tokens_(text, source_name, access), source_(source_name), base_dir_(base_dir) {
    report_.set_access(access);
  }

  PbrtImport run();

  // The directives, one each (d is the directive's own token).
  using Directive = void (Builder::*)(const PbrtToken& d);
  // Transforms.
  void identity(const PbrtToken& d);
  void translate(const PbrtToken& d);
  void scale(const PbrtToken& d);
  void rotate(const PbrtToken& d);
  void look_at(const PbrtToken& d);
  void transform(const PbrtToken& d);
  void concat_transform(const PbrtToken& d);
  void coordinate_system(const PbrtToken& d);
  void coord_sys_transform(const PbrtToken& d);
  void active_transform(const PbrtToken& d);
  void transform_times(const PbrtToken& d);
  // Options, before WorldBegin.
  void camera(const PbrtToken& d);
  void film(const PbrtToken& d);
  void sampler(const PbrtToken& d);
  void integrator(const PbrtToken& d);
  void pixel_filter(const PbrtToken& d);
  void accelerator(const PbrtToken& d);
  void color_space(const PbrtToken& d);
  void option(const PbrtToken& d);
  // The world.
  void world_begin(const PbrtToken& d);
  void world_end(const PbrtToken& d);
  void attribute_begin(const PbrtToken& d);
  void attribute_end(const PbrtToken& d);
  void attribute(const PbrtToken& d);
  void reverse_orientation(const PbrtToken& d);
  void material(const PbrtToken& d);
  void make_named_material(const PbrtToken& d);
  void named_material(const PbrtToken& d);
  void texture(const PbrtToken& d);
  void light_source(const PbrtToken& d);
  void area_light_source(const PbrtToken& d);
  void shape(const PbrtToken& d);
  void object_begin(const PbrtToken& d);
  void object_end(const PbrtToken& d);
  void object_instance(const PbrtToken& d);
  void make_named_medium(const PbrtToken& d);
  void medium_interface(const PbrtToken& d);
  void include(const PbrtToken& d);

 private:
  // Runs the directive d names, or fails naming it if pbrt has no such directive.
  void dispatch(const PbrtToken& d);

  // Reading directive arguments.
  std::string read_string(const PbrtToken& directive);
  std::vector<double> read_numbers(const PbrtToken& directive, std::size_t count);
  PbrtParams read_params();
  PbrtParam read_param(const PbrtToken& declaration);

  // Multiplies t onto the current transform (or replaces it), and fails naming d if the
  // result overflows.
  void apply(const PbrtToken& d, const Transform& t, bool replace);
  Transform checked(const PbrtToken& d, Transform (*make)(const std::vector<double>&), const std::vector<double>& v);
  void require_world(const PbrtToken& d, bool inside) const;

  int current_material();
  int make_material(const std::string& name, const std::string& type, const PbrtParams& params, const PbrtPlace& at);
  void add_mesh(TriangleMesh mesh, std::optional<PbrtEmission> emission, const PbrtPlace& place,
                std::optional<EmitterSphere> sphere = std::nullopt);
  void finish(PbrtImport& out);

  PbrtTokenStream tokens_;
  std::string source_, base_dir_;
  Scene scene_;
  ImportReport report_;
  PbrtTextures textures_{scene_, report_, base_dir_};
  std::map<std::pair<int, int>, int> masked_materials_;  // (material, alpha texture) -> material
  std::vector<PbrtImageEnvironment> image_environments_;  // made lights in finish()

  GraphicsState gs_;
  std::vector<std::pair<char, GraphicsState>> stack_;  // 'a' attributes, 't' transform, 'o' object
  std::map<std::string, Transform> named_coordinates_;
  std::map<std::string, int> named_materials_;
  std::map<std::string, ObjectDefinition> objects_;
  std::string current_object_;
  bool in_object_ = false;
  bool in_world_ = false;
  bool end_time_only_ = false;  // ActiveTransform EndTime: motion blur's second transform

  Transform camera_from_world_;
  PbrtPlace camera_place_;
  double fov_ = 90;
  // The Camera directive's other settings, applied with the camera's frame in finish().
  Projection projection_ = Projection::kPerspective;
  double screen_height_ = 0;  // orthographic: the screen window's height; 0: pbrt's default
  double lens_radius_ = 0, focal_distance_ = 1e6;
  int width_ = 1280, height_ = 720;
  int default_material_ = -1;
  std::set<int> interface_materials_;  // pbrt's "interface": no surface at all
  // Per scene mesh: what it emits, and where it was said. Lights are made in finish(), after
  // the camera's mirroring has moved the meshes.
  struct PendingEmitter {
    Emission emission;
    PbrtPlace place;
  };
  std::vector<std::optional<PendingEmitter>> emitters_;
  std::size_t triangles_ = 0;
  std::size_t degenerate_ = 0;
};

}  // namespace radiant::pbrt
