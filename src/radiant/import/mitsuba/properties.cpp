#include "radiant/import/mitsuba/properties.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "radiant/import/common/excerpt.h"
#include "radiant/import/mitsuba/spectrum.h"

namespace radiant {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Splits at commas and white space, dropping empty pieces.
std::vector<std::string_view> split_list(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ',' || std::isspace(static_cast<unsigned char>(s[i])))) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ',' && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

// Built with append: GCC 12 warns falsely (-Wrestrict) about "\"" + std::string(...).
std::string quoted(std::string_view s) { return std::string(1, '"').append(s).append(1, '"'); }

float to_float(std::string_view text, const MitsubaElement& where) {
  const std::string_view t = trim(text);
  double v = 0;
  const char* begin = t.data();
  if (!t.empty() && t.front() == '+') ++begin;
  const auto [end, ec] = std::from_chars(begin, t.data() + t.size(), v);
  if (t.empty() || ec == std::errc::invalid_argument || end != t.data() + t.size())
    where.fail(quoted(t) + " is not a number");
  if (ec == std::errc::result_out_of_range || !std::isfinite(v) || std::abs(v) > std::numeric_limits<float>::max())
    where.fail("the number " + std::string(t) + " is not finite in single precision");
  return static_cast<float>(v);
}

const MitsubaElement* typed(const MitsubaElement* p, std::initializer_list<std::string_view> tags) {
  if (!p) return nullptr;
  if (std::find(tags.begin(), tags.end(), p->tag) == tags.end()) {
    std::string list;
    for (std::string_view t : tags) list += (list.empty() ? "<" : ", <") + std::string(t) + ">";
    p->fail("expected " + list);
  }
  return p;
}

std::vector<SpectrumSample> parse_spectrum_samples(const MitsubaElement& e, const std::string& value) {
  std::vector<SpectrumSample> samples;
  for (std::string_view piece : split_list(value)) {
    const auto colon = piece.find(':');
    if (colon == std::string_view::npos) e.fail("expected wavelength:value pairs, found \"" + std::string(piece) + "\"");
    const float lambda = to_float(piece.substr(0, colon), e), v = to_float(piece.substr(colon + 1), e);
    if (!(lambda > 0)) e.fail("wavelength " + std::string(piece.substr(0, colon)) + " must be > 0");
    if (!samples.empty() && !(lambda > samples.back().wavelength_nm)) e.fail("wavelengths must increase");
    samples.push_back({lambda, v});
  }
  if (samples.empty()) e.fail("the spectrum is empty");
  return samples;
}

Rgb spectrum_color(const MitsubaElement& e, ColorKind kind, const std::string& plugin, ImportReport& report,
                   Rgb fallback) {
  if (e.find_attribute("type") || e.find_attribute("filename") || !e.children.empty()) {
    report.count(plugin + ": spectrum '" + e.name() + "' given by " +
                  (e.find_attribute("filename") ? "a file" : "a plugin"));
    for (const MitsubaElement& c : e.children) c.used = true;
    return fallback;
  }
  const std::string& value = e.attribute("value");
  if (value.find(':') == std::string::npos) return Rgb(to_float(value, e));  // a constant spectrum
  const auto samples = parse_spectrum_samples(e, value);
  return spectrum_to_rgb(samples, kind == ColorKind::kReflectance ? SpectrumUse::kReflectance : SpectrumUse::kEmission);
}

}  // namespace

float parse_mitsuba_float(const std::string& text, const MitsubaElement& where) { return to_float(text, where); }

std::vector<float> parse_mitsuba_floats(const std::string& text, const MitsubaElement& where) {
  std::vector<float> out;
  for (std::string_view piece : split_list(text)) out.push_back(to_float(piece, where));
  return out;
}

const MitsubaElement* find_parameter(const MitsubaElement& object, std::string_view name) {
  const MitsubaElement* found = nullptr;
  for (const MitsubaElement& c : object.children) {
    const std::string* n = c.find_attribute("name");
    if (!n || *n != name) continue;
    if (found) c.fail("parameter \"" + std::string(name) + "\" is given twice");
    found = &c;
  }
  if (found) found->used = true;
  return found;
}

float float_parameter(const MitsubaElement& object, std::string_view name, float fallback) {
  const MitsubaElement* p = typed(find_parameter(object, name), {"float", "integer"});
  return p ? to_float(p->attribute("value"), *p) : fallback;
}

int integer_parameter(const MitsubaElement& object, std::string_view name, int fallback, int lo, int hi) {
  const MitsubaElement* p = typed(find_parameter(object, name), {"integer"});
  if (!p) return fallback;
  const std::string_view t = trim(p->attribute("value"));
  long long v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec == std::errc::invalid_argument || end != t.data() + t.size())
    p->fail("\"" + std::string(t) + "\" is not an integer");
  if (ec == std::errc::result_out_of_range || v < lo || v > hi)
    p->fail("value " + std::string(t) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

bool boolean_parameter(const MitsubaElement& object, std::string_view name, bool fallback) {
  const MitsubaElement* p = typed(find_parameter(object, name), {"boolean"});
  if (!p) return fallback;
  std::string v(trim(p->attribute("value")));
  for (char& c : v) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (v == "true") return true;
  if (v == "false") return false;
  p->fail("\"" + v + "\" is not true or false");
}

std::string string_parameter(const MitsubaElement& object, std::string_view name, std::string fallback) {
  const MitsubaElement* p = typed(find_parameter(object, name), {"string"});
  return p ? p->attribute("value") : fallback;
}

Vec3 xyz_attributes(const MitsubaElement& e, float fallback) {
  if (const std::string* value = e.find_attribute("value")) {
    for (const char* axis : {"x", "y", "z"})
      if (e.find_attribute(axis)) e.fail("give either value or x, y, z, not both");
    const std::vector<float> v = parse_mitsuba_floats(*value, e);
    if (v.size() == 1) return {v[0], v[0], v[0]};
    if (v.size() != 3) e.fail("expected 3 numbers, found " + std::to_string(v.size()));
    return {v[0], v[1], v[2]};
  }
  Vec3 out{fallback, fallback, fallback};
  if (const std::string* x = e.find_attribute("x")) out.x = to_float(*x, e);
  if (const std::string* y = e.find_attribute("y")) out.y = to_float(*y, e);
  if (const std::string* z = e.find_attribute("z")) out.z = to_float(*z, e);
  return out;
}

std::optional<Vec3> vector_parameter(const MitsubaElement& object, std::string_view name) {
  const MitsubaElement* p = typed(find_parameter(object, name), {"point", "vector"});
  if (!p) return std::nullopt;
  if (const std::string* value = p->find_attribute("value"); value && parse_mitsuba_floats(*value, *p).size() != 3)
    p->fail("expected 3 numbers");
  return xyz_attributes(*p, 0);
}

std::string plugin_name(const MitsubaElement& object) { return excerpt(object.tag) + " '" + excerpt(object.type()) + "'"; }

Rgb color_parameter(const MitsubaElement& object, std::string_view name, Rgb fallback, ColorKind kind,
                    ImportReport& report) {
  const MitsubaElement* p = find_parameter(object, name);
  if (!p) return fallback;
  const std::string plugin = plugin_name(object);
  Rgb c = fallback;
  if (p->tag == "rgb") {
    const std::vector<float> v = parse_mitsuba_floats(p->attribute("value"), *p);
    if (v.size() == 1) {
      c = Rgb(v[0]);
    } else if (v.size() == 3) {
      c = Rgb(v[0], v[1], v[2]);
    } else {
      p->fail("expected 3 numbers, found " + std::to_string(v.size()));
    }
  } else if (p->tag == "float" || p->tag == "integer") {
    c = Rgb(to_float(p->attribute("value"), *p));
  } else if (p->tag == "spectrum") {
    c = spectrum_color(*p, kind, plugin, report, fallback);
  } else if (p->tag == "texture" || p->tag == "ref") {
    report.count(plugin + ": textured '" + std::string(name) + "'");
    for (const MitsubaElement& child : p->children) child.used = true;
    return fallback;
  } else {
    p->fail("expected <rgb>, <spectrum> or <float>");
  }
  if (!c.is_finite()) p->fail("the colour is not finite");
  if (kind == ColorKind::kReflectance) {
    const Rgb clamped{std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f), std::clamp(c.b, 0.0f, 1.0f)};
    if (!(clamped == c)) report.count(plugin + ": '" + std::string(name) + "' outside [0, 1] clamped");
    return clamped;
  }
  if (p->tag == "spectrum" && c.min_component() < 0) {  // a saturated spectrum lies outside the RGB gamut
    report.count(plugin + ": spectrum '" + std::string(name) + "' outside the RGB gamut clamped");
    return {std::max(c.r, 0.0f), std::max(c.g, 0.0f), std::max(c.b, 0.0f)};
  }
  if (c.min_component() < 0) p->fail("'" + std::string(name) + "' must not be negative");
  return c;
}

void note_unused(const MitsubaElement& object, ImportReport& report) {
  for (const MitsubaElement& c : object.children) {
    if (c.used) continue;
    const std::string n = c.name();
    if (c.tag == "ref" || n.empty()) {
      report.count(plugin_name(object) + ": nested " + (c.tag == "ref" ? "reference" : plugin_name(c)));
    } else {
      report.count(plugin_name(object) + ": parameter '" + excerpt(n) + "'");
    }
  }
}

}  // namespace radiant
