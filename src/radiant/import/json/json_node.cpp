#include "radiant/import/json/json_node.h"

#include <cmath>
#include <sstream>

#include "radiant/import/common/excerpt.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string Bounds::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return (lo_open ? "in (" : "in [") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + format_number(hi);
  return "any number";
}

std::string json_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

void JsonNode::fail(const std::string& what) const { throw SceneError(*file_, pointer_, what); }

void JsonNode::warn(const std::string& what) const {
  report_->warn(*file_, (pointer_.empty() ? "" : pointer_ + ": ") + what);
}

void JsonNode::expect(bool ok, const char* expected) const {
  if (!ok) fail(std::string("expected ") + expected + ", got " + value_->type_name());
}

void JsonNode::expect_object() const { expect(value_->is_object(), "an object"); }

void JsonNode::allow_only(const std::vector<std::string_view>& allowed) const {
  expect_object();
  for (const auto& [key, value] : value_->items()) {
    bool known = false;
    for (std::string_view a : allowed) known = known || a == key;
    if (known) continue;
    std::string list;
    for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    child(key).fail("unknown key (expected one of: " + list + ")");
  }
}

bool JsonNode::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonNode JsonNode::child(const std::string& key) const {
  static const nlohmann::json missing;
  const auto it = value_->is_object() ? value_->find(key) : value_->end();
  return {it != value_->end() ? *it : missing, pointer_ + "/" + json_pointer_token(excerpt(key)), *file_, *report_};
}

JsonNode JsonNode::at(const std::string& key) const {
  expect_object();
  if (!value_->contains(key)) child(key).fail("missing required key");
  return child(key);
}

std::optional<JsonNode> JsonNode::find(const std::string& key) const {
  expect_object();
  if (!value_->contains(key)) return std::nullopt;
  return child(key);
}

std::vector<std::pair<std::string, JsonNode>> JsonNode::members() const {
  expect_object();
  std::vector<std::pair<std::string, JsonNode>> out;
  for (const auto& [key, value] : value_->items()) out.emplace_back(key, child(key));
  return out;
}

std::vector<JsonNode> JsonNode::elements(std::optional<std::size_t> size) const {
  expect(value_->is_array(), "an array");
  if (size && value_->size() != *size)
    fail("expected an array of " + std::to_string(*size) + " elements, got " +
         std::to_string(value_->size()));
  std::vector<JsonNode> out;
  for (std::size_t i = 0; i < value_->size(); ++i)
    out.emplace_back((*value_)[i], pointer_ + "/" + std::to_string(i), *file_, *report_);
  return out;
}

float JsonNode::number(Bounds bounds) const {
  expect(value_->is_number(), "a number");
  // The check is made in float: 1e300 is a finite double but would become inf here.
  const double d = value_->get<double>();
  const auto v = static_cast<float>(d);
  // (A number built here rather than read, such as a texture's mean, may be inf or NaN
  // itself, which JSON would print as null.)
  if (!std::isfinite(v)) fail("number " + (std::isfinite(d) ? value_->dump() : format_number(d)) + " is not finite in single precision");
  if (!bounds.contains(v)) fail("value " + format_number(v) + " must be " + bounds.describe());
  return v;
}

int JsonNode::integer(int lo, int hi) const {
  expect(value_->is_number_integer(), "an integer");
  // Unsigned values above INT64_MAX would wrap in get<int64_t>; they are out of range anyway.
  constexpr auto kInt64Max = std::numeric_limits<std::int64_t>::max();
  const bool huge = value_->is_number_unsigned() && value_->get<std::uint64_t>() > std::uint64_t(kInt64Max);
  const std::int64_t v = huge ? kInt64Max : value_->get<std::int64_t>();
  if (v < lo || v > hi)
    fail("value " + value_->dump() + " must be in [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]");
  return static_cast<int>(v);
}

bool JsonNode::boolean() const {
  expect(value_->is_boolean(), "true or false");
  return value_->get<bool>();
}

std::string JsonNode::string() const {
  expect(value_->is_string(), "a string");
  return value_->get<std::string>();
}

std::size_t JsonNode::choice(std::initializer_list<std::string_view> words) const {
  const std::string s = string();
  std::size_t i = 0;
  std::string list;
  for (std::string_view w : words) {
    if (w == s) return i;
    list += (i++ == 0 ? "" : ", ") + std::string(w);
  }
  fail("unknown value \"" + s + "\" (expected one of: " + list + ")");
}

Vec3 JsonNode::vec3(Bounds bounds) const {
  const auto e = elements(3);
  return {e[0].number(bounds), e[1].number(bounds), e[2].number(bounds)};
}

Rgb JsonNode::rgb(Bounds bounds) const {
  if (value_->is_number()) return Rgb(number(bounds));
  if (!value_->is_array())
    fail(std::string("expected [r, g, b] or a number, got ") + value_->type_name());
  const auto e = elements(3);
  return {e[0].number(bounds), e[1].number(bounds), e[2].number(bounds)};
}

float JsonNode::number_or(const std::string& key, float fallback, Bounds bounds) const {
  const auto n = find(key);
  return n ? n->number(bounds) : fallback;
}

bool JsonNode::boolean_or(const std::string& key, bool fallback) const {
  const auto n = find(key);
  return n ? n->boolean() : fallback;
}

Vec3 JsonNode::vec3_or(const std::string& key, Vec3 fallback, Bounds bounds) const {
  const auto n = find(key);
  return n ? n->vec3(bounds) : fallback;
}

Rgb JsonNode::rgb_or(const std::string& key, Rgb fallback, Bounds bounds) const {
  const auto n = find(key);
  return n ? n->rgb(bounds) : fallback;
}

}  // namespace radiant
