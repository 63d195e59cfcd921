#include "radiant/import/mesh/bezier_file.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "radiant/import/common/excerpt.h"
#include "radiant/import/common/scene_text.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

struct LineReader {
  std::istringstream in;
  const std::string& source;
  int line = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw SceneError(source + ":" + std::to_string(line), "", what);
  }

  // The next non-blank line split at commas, or fail.
  std::vector<std::string> fields(const char* what) {
    std::string text;
    while (std::getline(in, text)) {
      ++line;
      if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
      std::vector<std::string> out;
      std::stringstream ss(text);
      std::string field;
      while (std::getline(ss, field, ',')) out.push_back(field);
      return out;
    }
    ++line;
    fail(std::string("unexpected end of file, expected ") + what);
  }

  long integer(const std::string& field, long lo, long hi) const {
    std::size_t end = 0;
    long v = 0;
    try {
      v = std::stol(field, &end);
    } catch (const std::exception&) {
      fail("'" + excerpt(field) + "' is not an integer");
    }
    if (field.find_first_not_of(" \t\r", end) != std::string::npos) fail("'" + excerpt(field) + "' is not an integer");
    if (v < lo || v > hi) fail(std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }

  float number(const std::string& field) const {
    std::size_t end = 0;
    float v = 0;
    try {
      v = std::stof(field, &end);
    } catch (const std::exception&) {
      fail("'" + excerpt(field) + "' is not a finite number");
    }
    if (field.find_first_not_of(" \t\r", end) != std::string::npos || !std::isfinite(v))
      fail("'" + excerpt(field) + "' is not a finite number");
    return v;
  }
};

constexpr long kMaxCount = 1 << 20;


}  // namespace

BezierPatches parse_bezier_patches(const std::string& text, const std::string& source_name) {
  LineReader r{std::istringstream(text), source_name};
  BezierPatches out;
  auto count_fields = r.fields("the number of patches");
  if (count_fields.size() != 1) r.fail("expected the number of patches");
  const long patch_count = r.integer(count_fields[0], 1, kMaxCount);
  std::vector<std::array<long, 16>> raw(static_cast<std::size_t>(patch_count));
  for (auto& patch : raw) {
    const auto f = r.fields("a patch's 16 control-point indices");
    if (f.size() != 16) r.fail("a patch needs 16 control-point indices, got " + std::to_string(f.size()));
    for (int i = 0; i < 16; ++i) patch[i] = r.integer(f[i], 1, kMaxCount);
  }
  const auto point_count_fields = r.fields("the number of control points");
  if (point_count_fields.size() != 1) r.fail("expected the number of control points");
  const long point_count = r.integer(point_count_fields[0], 1, kMaxCount);
  for (long i = 0; i < point_count; ++i) {
    const auto f = r.fields("a control point x,y,z");
    if (f.size() != 3) r.fail("a control point needs 3 coordinates, got " + std::to_string(f.size()));
    out.points.push_back({r.number(f[0]), r.number(f[1]), r.number(f[2])});
  }
  for (const auto& patch : raw) {
    std::array<std::uint32_t, 16> p{};
    for (int i = 0; i < 16; ++i) {
      if (patch[i] > point_count)
        throw SceneError(source_name, "", "control-point index " + std::to_string(patch[i]) + " exceeds the " +
                                              std::to_string(point_count) + " points");
      p[i] = static_cast<std::uint32_t>(patch[i] - 1);
    }
    out.patches.push_back(p);
  }
  return out;
}

BezierPatches load_bezier_file(const std::string& path) {
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const std::runtime_error& e) {
    throw SceneError(path, "", std::string("cannot open patch file: ") + e.what());
  }
  return parse_bezier_patches(text, path);
}

}  // namespace radiant
