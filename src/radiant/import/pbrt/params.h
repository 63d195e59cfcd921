#pragma once
// A pbrt-v4 parameter list: `"type name" value` or `"type name" [values]` pairs after a
// directive. Lookups mark a parameter used, so whatever the importer never asked for can be
// reported as unsupported.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "radiant/color/rgb.h"
#include "radiant/math/vec.h"
#include "radiant/import/pbrt/tokenizer.h"

namespace radiant {

struct PbrtParam {
  std::string type;  // as written: "float", "rgb", "point3", "texture", ...
  std::string name;
  PbrtPlace place;
  std::vector<double> numbers;
  std::vector<std::string> strings;
  std::vector<bool> bools;
  mutable bool used = false;
  // A texture-valued parameter the importer has bound to a texture (pbrt/textures.h), so the
  // material parameter readers do not count it as unsupported.
  mutable bool bound = false;

  // "float roughness": how messages and the unsupported list name it.
  std::string declaration() const { return type + " " + name; }
};

class PbrtParams {
 public:
  void add(PbrtParam p) { params_.push_back(std::move(p)); }
  bool empty() const { return params_.empty(); }

  // The parameter of that name (the last one if repeated), marked used; nullptr if absent.
  const PbrtParam* find(const std::string& name) const;
  bool has(const std::string& name) const { return find_unmarked(name) != nullptr; }

  // Single values with a default. A value of the wrong type or count throws SceneError
  // naming the parameter's place.
  double number(const std::string& name, double fallback) const;
  int integer(const std::string& name, int fallback, int lo, int hi) const;
  bool boolean(const std::string& name, bool fallback) const;
  std::string string(const std::string& name, const std::string& fallback) const;
  // An "rgb"/"color" triple, or a single "float" as grey; nullopt if absent.
  std::optional<Rgb> rgb(const std::string& name) const;

  // Arrays: a multiple of the tuple size ("point3 P", "normal N", "point2 uv", "integer indices").
  std::vector<Vec3> vec3s(const std::string& name) const;
  std::vector<Vec2> vec2s(const std::string& name) const;
  std::vector<long long> integers(const std::string& name) const;

  // Parameters nobody looked up, in the order they were written.
  std::vector<const PbrtParam*> unused() const;

 private:
  const PbrtParam* find_unmarked(const std::string& name) const;
  std::vector<PbrtParam> params_;
};

// The tuple size of a parameter type ("point3": 3), or 0 for an unknown type.
std::size_t pbrt_type_arity(const std::string& type);

}  // namespace radiant
