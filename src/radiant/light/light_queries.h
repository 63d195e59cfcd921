#pragma once
// The queries every renderer makes of the lights, one visitor each over the Light variant, so
// that no renderer tests light types itself. A type is an infinite light by its interface
// (the InfiniteLight concept: le() and pdf_li(receiver, normal, wi)), not by a list of names,
// so a new sky-like light reaches every renderer; delta_lights.cpp, which must give every type
// a point-like form, fails to compile for a type it does not know.

#include <variant>

#include "radiant/light/light.h"
#include "radiant/util/visit.h"

namespace radiant {

// Lights that surround the scene (sky, environment): rays that escape see them.
template <class L>
concept InfiniteLight = requires(const L& l, Vec3 v) {
  { l.le(v) } -> std::convertible_to<Rgb>;
  { l.pdf_li(v, v, v) } -> std::convertible_to<float>;
};

inline bool is_infinite_light(const Light& light) {
  return switch_visit([](const auto& l) { return InfiniteLight<std::decay_t<decltype(l)>>; }, light);
}

inline LightSample sample_light(const Light& light, Vec3 p, Vec3 n, Vec2 u) {
  return switch_visit([&](const auto& l) { return l.sample_li(p, n, u); }, light);
}

// Radiance an escaping ray sees from this light (0 unless it is infinite).
inline Rgb escaped_radiance(const Light& light, Vec3 direction) {
  return switch_visit([&](const auto& l) -> Rgb {
    if constexpr (InfiniteLight<std::decay_t<decltype(l)>>) return l.le(direction);
    else return Rgb(0);
  }, light);
}

// Solid-angle density with which sample_light would pick direction wi towards an infinite light.
inline float infinite_light_pdf(const Light& light, Vec3 p, Vec3 n, Vec3 wi) {
  return switch_visit([&](const auto& l) -> float {
    if constexpr (InfiniteLight<std::decay_t<decltype(l)>>) return l.pdf_li(p, n, wi);
    else return 0.0f;
  }, light);
}

}  // namespace radiant
