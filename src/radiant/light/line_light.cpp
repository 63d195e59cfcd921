#include "radiant/light/line_light.h"

#include <cmath>

namespace radiant {
namespace {

// The receiver seen in the line's own coordinates: the foot of the perpendicular, the
// distance d to it, and the signed positions s0, s1 of the ends measured from the foot.
struct LineView {
  Vec3 axis, foot;
  float d = 0, s0 = 0, s1 = 0;
};

LineView view_of(const LineLight& line, Vec3 receiver) {
  LineView v;
  const float len = line.length();
  v.axis = (line.p1 - line.p0) / len;
  const float t = dot(receiver - line.p0, v.axis);
  v.foot = line.p0 + v.axis * t;
  v.d = radiant::length(receiver - v.foot);
  v.s0 = -t;
  v.s1 = len - t;
  return v;
}

// On (or nearly on) the line's extension the angles collapse; sample uniformly by length.
bool is_on_axis(const LineView& v) { return v.d <= 1e-6f * (std::abs(v.s0) + std::abs(v.s1)); }

}  // namespace

LightSample LineLight::sample_li(Vec3 receiver, Vec3 /*receiver_normal*/, Vec2 u) const {
  const LineView v = view_of(*this, receiver);
  Vec3 point;
  Rgb value;
  if (is_on_axis(v)) {
    const float s = v.s0 + (v.s1 - v.s0) * u.x;
    point = v.foot + v.axis * s;
    const float r2 = s * s;
    if (r2 == 0) return {};
    value = intensity * ((v.s1 - v.s0) / r2);
  } else {
    const float phi0 = std::atan2(v.s0, v.d), phi1 = std::atan2(v.s1, v.d);
    const float phi = phi0 + (phi1 - phi0) * u.x;
    point = v.foot + v.axis * (v.d * std::tan(phi));
    value = intensity * ((phi1 - phi0) / v.d);
  }
  const Vec3 to_point = point - receiver;
  const float r = radiant::length(to_point);
  if (r == 0) return {};
  return {value, to_point / r, r, 1, true};
}

float LineLight::pdf_along(Vec3 receiver, Vec3 point) const {
  const LineView v = view_of(*this, receiver);
  if (is_on_axis(v)) return 1 / (v.s1 - v.s0);
  const float phi0 = std::atan2(v.s0, v.d), phi1 = std::atan2(v.s1, v.d);
  const float r2 = length_squared(point - receiver);
  // d(phi) = d dl / r^2 along the line.
  return v.d / ((phi1 - phi0) * r2);
}

}  // namespace radiant
