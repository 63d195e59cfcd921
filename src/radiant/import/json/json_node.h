#pragma once
// A JSON value together with the file and JSON pointer it came from, so that every check the
// scene loader makes can fail with a one-line SceneError naming the exact place
// ("scene.json: /lights/0/intensity: value -1 must be >= 0"). Internal to the scene loader.

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "radiant/color/rgb.h"
#include "radiant/import/common/import_report.h"
#include "radiant/math/vec.h"

namespace radiant {

// An accepted range of numbers; each end open or closed.
struct Bounds {
  float lo = -std::numeric_limits<float>::infinity();
  float hi = std::numeric_limits<float>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(float v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string describe() const;  // "[0, 1]", "> 0", ...
};

inline constexpr Bounds kAnyNumber{};
inline constexpr Bounds kNonNegative{0, std::numeric_limits<float>::infinity(), false, false};
inline constexpr Bounds kPositive{0, std::numeric_limits<float>::infinity(), true, false};
inline constexpr Bounds kUnitInterval{0, 1, false, false};

class JsonNode {
 public:
  // Warnings (warn()) go to `report`, which every node read from this one shares.
  JsonNode(const nlohmann::json& value, std::string pointer, const std::string& file, ImportReport& report)
      : value_(&value), pointer_(std::move(pointer)), file_(&file), report_(&report) {}

  const nlohmann::json& json() const { return *value_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& file() const { return *file_; }
  [[noreturn]] void fail(const std::string& what) const;
  // A warning naming this place ("scene.json: /objects/2/indices: what").
  void warn(const std::string& what) const;
  // Where warnings go, for readers of other files this one names (mesh files).
  ImportReport& report() const { return *report_; }

  // --- objects
  bool is_object() const { return value_->is_object(); }
  void expect_object() const;
  // Fails on the first key not in `allowed`, naming it.
  void allow_only(const std::vector<std::string_view>& allowed) const;
  bool has(const std::string& key) const;
  // The member `key`; fails if it is missing.
  JsonNode at(const std::string& key) const;
  std::optional<JsonNode> find(const std::string& key) const;
  std::vector<std::pair<std::string, JsonNode>> members() const;

  // --- arrays
  bool is_array() const { return value_->is_array(); }
  // The elements of an array, which must have `size` elements if size is given.
  std::vector<JsonNode> elements(std::optional<std::size_t> size = std::nullopt) const;

  // --- leaves; each checks the type and that numbers are finite (in float) and in bounds
  float number(Bounds bounds = kAnyNumber) const;
  int integer(int lo, int hi) const;
  bool boolean() const;
  std::string string() const;
  // One of the given words; returns its position in the list.
  std::size_t choice(std::initializer_list<std::string_view> words) const;
  Vec3 vec3(Bounds bounds = kAnyNumber) const;  // [x, y, z]
  Rgb rgb(Bounds bounds = kNonNegative) const;  // [r, g, b], or one number for grey

  // --- optional members with defaults
  float number_or(const std::string& key, float fallback, Bounds bounds = kAnyNumber) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  Vec3 vec3_or(const std::string& key, Vec3 fallback, Bounds bounds = kAnyNumber) const;
  Rgb rgb_or(const std::string& key, Rgb fallback, Bounds bounds = kNonNegative) const;

 private:
  void expect(bool ok, const char* expected) const;
  JsonNode child(const std::string& key) const;

  const nlohmann::json* value_;
  std::string pointer_;
  const std::string* file_;
  ImportReport* report_;
};

// Shortest natural decimal form for messages: 0.5, 1e+39.
std::string format_number(double v);

// "~" and "/" escaped as JSON pointers require (RFC 6901).
std::string json_pointer_token(const std::string& key);

}  // namespace radiant
