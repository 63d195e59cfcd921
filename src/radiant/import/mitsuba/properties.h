#pragma once
// Reading the parameters of a Mitsuba object element (<float name="fov" value="39"/>, <rgb>,
// <spectrum>, <point>, ...): each lookup marks the parameter used, checks its type and range,
// and fails naming the element's file:line:column. What the importer cannot express is
// counted in the ImportReport and said in one warning. Internal to the Mitsuba importer.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "radiant/color/rgb.h"
#include "radiant/math/vec.h"
#include "radiant/import/common/import_report.h"
#include "radiant/import/mitsuba/xml.h"

namespace radiant {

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

// <rgb>, <float> (grey) or <spectrum> (converted, see mitsuba/spectrum.h); a texture or
// anything else is noted as unsupported and gives `fallback`.
Rgb color_parameter(const MitsubaElement& object, std::string_view name, Rgb fallback, ColorKind kind,
                    ImportReport& report);

// The plugin as it reads in warnings: "bsdf 'roughplastic'".
std::string plugin_name(const MitsubaElement& object);
// Notes every child of `object` that nobody read as unsupported ("bsdf 'diffuse': parameter 'foo'").
void note_unused(const MitsubaElement& object, ImportReport& report);

}  // namespace radiant
