#include "radiant/import/pbrt/params.h"

#include <cmath>
#include <cstdio>

#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

[[noreturn]] void fail(const PbrtParam& p, const std::string& what) {
  throw SceneError(p.place.str(), "", "parameter \"" + p.declaration() + "\": " + what);
}

// Round-trip precision; integral values print without a fraction.
std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool is_one_of(const std::string& s, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (s == n) return true;
  return false;
}

bool is_numeric_type(const std::string& type) {
  return is_one_of(type, {"integer", "float", "point2", "vector2", "point3", "vector3", "point", "vector",
                          "normal", "normal3", "rgb", "color", "blackbody"});
}

void expect_numbers(const PbrtParam& p, std::size_t count) {
  if (!is_numeric_type(p.type)) fail(p, "expected a numeric type, not \"" + p.type + "\"");
  if (p.numbers.size() != count)
    fail(p, "expected " + std::to_string(count) + " value(s), got " + std::to_string(p.numbers.size()));
}

}  // namespace

std::size_t pbrt_type_arity(const std::string& type) {
  if (is_one_of(type, {"integer", "float", "bool", "string", "texture", "spectrum", "blackbody"})) return 1;
  if (is_one_of(type, {"point2", "vector2"})) return 2;
  if (is_one_of(type, {"point3", "vector3", "point", "vector", "normal", "normal3", "rgb", "color"})) return 3;
  return 0;
}

const PbrtParam* PbrtParams::find_unmarked(const std::string& name) const {
  for (auto it = params_.rbegin(); it != params_.rend(); ++it)
    if (it->name == name) return &*it;
  return nullptr;
}

const PbrtParam* PbrtParams::find(const std::string& name) const {
  // Every parameter of that name counts as used: the last one wins, as in pbrt.
  const PbrtParam* found = nullptr;
  for (const PbrtParam& p : params_)
    if (p.name == name) {
      p.used = true;
      found = &p;
    }
  return found;
}

double PbrtParams::number(const std::string& name, double fallback) const {
  const PbrtParam* p = find(name);
  if (!p) return fallback;
  expect_numbers(*p, 1);
  return p->numbers[0];
}

int PbrtParams::integer(const std::string& name, int fallback, int lo, int hi) const {
  const PbrtParam* p = find(name);
  if (!p) return fallback;
  expect_numbers(*p, 1);
  const double v = p->numbers[0];
  if (v != std::floor(v)) fail(*p, "expected an integer");
  if (v < lo || v > hi)
    fail(*p, "value " + format_number(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

bool PbrtParams::boolean(const std::string& name, bool fallback) const {
  const PbrtParam* p = find(name);
  if (!p) return fallback;
  if (p->type != "bool") fail(*p, "expected type \"bool\"");
  if (p->bools.size() != 1) fail(*p, "expected one value");
  return p->bools[0];
}

std::string PbrtParams::string(const std::string& name, const std::string& fallback) const {
  const PbrtParam* p = find(name);
  if (!p) return fallback;
  if (p->strings.size() != 1) fail(*p, "expected one string");
  return p->strings[0];
}

std::optional<Rgb> PbrtParams::rgb(const std::string& name) const {
  const PbrtParam* p = find(name);
  if (!p) return std::nullopt;
  if (p->type == "float") {
    expect_numbers(*p, 1);
    return Rgb(static_cast<float>(p->numbers[0]));
  }
  if (p->type != "rgb" && p->type != "color") fail(*p, "expected an \"rgb\" colour");
  expect_numbers(*p, 3);
  return Rgb(static_cast<float>(p->numbers[0]), static_cast<float>(p->numbers[1]), static_cast<float>(p->numbers[2]));
}

std::vector<Vec3> PbrtParams::vec3s(const std::string& name) const {
  const PbrtParam* p = find(name);
  if (!p) return {};
  if (pbrt_type_arity(p->type) != 3 || !is_numeric_type(p->type)) fail(*p, "expected 3-component values");
  if (p->numbers.size() % 3 != 0) fail(*p, "the number of values is not a multiple of 3");
  std::vector<Vec3> out(p->numbers.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = Vec3(static_cast<float>(p->numbers[3 * i]), static_cast<float>(p->numbers[3 * i + 1]),
                  static_cast<float>(p->numbers[3 * i + 2]));
  return out;
}

std::vector<Vec2> PbrtParams::vec2s(const std::string& name) const {
  const PbrtParam* p = find(name);
  if (!p) return {};
  // pbrt-v3 files write uvs as "float uv" (or "float st"); pairs either way.
  if (p->type != "point2" && p->type != "vector2" && p->type != "float") fail(*p, "expected 2-component values");
  if (p->numbers.size() % 2 != 0) fail(*p, "the number of values is not a multiple of 2");
  std::vector<Vec2> out(p->numbers.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = Vec2(static_cast<float>(p->numbers[2 * i]), static_cast<float>(p->numbers[2 * i + 1]));
  return out;
}

std::vector<long long> PbrtParams::integers(const std::string& name) const {
  const PbrtParam* p = find(name);
  if (!p) return {};
  if (p->type != "integer") fail(*p, "expected type \"integer\"");
  std::vector<long long> out;
  out.reserve(p->numbers.size());
  for (double v : p->numbers) {
    if (v != std::floor(v) || std::abs(v) > 9e15) fail(*p, "expected integers");
    out.push_back(static_cast<long long>(v));
  }
  return out;
}

std::vector<const PbrtParam*> PbrtParams::unused() const {
  std::vector<const PbrtParam*> out;
  for (const PbrtParam& p : params_)
    if (!p.used) out.push_back(&p);
  return out;
}

}  // namespace radiant
