#pragma once
// Reading the parameters of a Mitsuba object element (<float name="fov" value="39"/>, <rgb>,
// <spectrum>, <point>, ...): each lookup marks the parameter used, checks its type and range,
// and fails naming the element's file:line:column. What the importer cannot express is
// tallied in MitsubaWarnings and printed once. Internal to the Mitsuba importer.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "radiant/color/rgb.h"
#include "radiant/math/vec.h"
#include "radiant/scene/mitsuba_xml.h"

namespace radiant {

// Unsupported plugins and parameters, by description, with how often each occurred.
class MitsubaWarnings {
 public:
  void note(const std::string& what) { ++counts_[what]; }
  bool empty() const { return counts_.empty(); }
  const std::map<std::string, int>& counts() const { return counts_; }
  // "texture 'bitmap' (x2), bsdf 'principled'" in alphabetical order.
  std::string summary() const;

 private:
  std::map<std::string, int> counts_;
};

// A number that is finite in single precision ("1e39" and "nan" are errors).
float parse_mitsuba_float(const std::string& text, const MitsubaElement& where);
// Numbers separated by commas and/or white space.
std::vector<float> parse_mitsuba_floats(const std::string& text, const MitsubaElement& where);

// The child of `object` that is a parameter called `name` (its "name" attribute), marked used;
// nullptr if there is none.
const MitsubaElement* find_parameter(const MitsubaElement& object, std::string_view name);

float float_parameter(const MitsubaElement& object, std::string_view name, float fallback);
int integer_parameter(const MitsubaElement& object, std::string_view name, int fallback, int lo, int hi);
bool boolean_parameter(const MitsubaElement& object, std::string_view name, bool fallback);
std::string string_parameter(const MitsubaElement& object, std::string_view name, std::string fallback);
// <point> or <vector>: value="x, y, z" or x= y= z= attributes (missing ones 0).
std::optional<Vec3> vector_parameter(const MitsubaElement& object, std::string_view name);
// The x, y, z attributes of an element (missing ones `fallback`), or its "value" list of three.
Vec3 xyz_attributes(const MitsubaElement& e, float fallback);

enum class ColorKind {
  kReflectance,  // clamped to [0, 1] (with a warning), as Radiant's reflectances must be
  kUnbounded,    // >= 0: radiance, intensity, IOR
};

// <rgb>, <float> (grey) or <spectrum> (converted, see mitsuba_spectrum.h); a texture or
// anything else is noted as unsupported and gives `fallback`.
Rgb color_parameter(const MitsubaElement& object, std::string_view name, Rgb fallback, ColorKind kind,
                    MitsubaWarnings& warnings);

// The plugin as it reads in warnings: "bsdf 'roughplastic'".
std::string plugin_name(const MitsubaElement& object);
// Notes every child of `object` that nobody read as unsupported ("bsdf 'diffuse': parameter 'foo'").
void note_unused(const MitsubaElement& object, MitsubaWarnings& warnings);

}  // namespace radiant
