#pragma once
// An image that a spot light casts, as a slide projector or a gobo does: the light's
// intensity in direction w is scaled by the image's value where w meets the image plane at
// unit distance along the light's axis. Spot lights (Mitsuba's spot "texture") and
// projectors (Mitsuba's projector, pbrt's projection light) are spot lights with a pattern.

#include <cmath>
#include <memory>

#include "radiant/material/texture.h"

namespace radiant {

struct LightPattern {
  std::shared_ptr<const Texture> image;  // none: no pattern
  // The image plane's axes (unit, perpendicular to the light's axis and to each other): the
  // point axis + s tan_x x_axis + t tan_y y_axis, s and t in [-1, 1], is image uv
  // ((s + 1) / 2, (t + 1) / 2). Importers choose their signs so the image is cast the
  // way round their renderer casts it.
  Vec3 x_axis{1, 0, 0}, y_axis{0, 0, 1};
  float tan_x = 1, tan_y = 1;  // half the image's width and height at unit distance
  // A projector casts nothing outside its image; a spot's pattern repeats as its texture
  // wraps (its cone bounds the light anyway).
  bool dark_outside = true;
  // Mitsuba's projector divides by cos^3 of the angle off the axis, so that a constant
  // image gives the plane z = 1 a constant irradiance (dw = cos^3 dA there).
  bool even_on_plane = false;

  explicit operator bool() const { return image != nullptr; }

  // The factor for direction w from the light (unit), `axis` the light's axis.
  Rgb at(Vec3 w, Vec3 axis) const {
    const float z = dot(w, axis);
    if (!(z > 0)) return Rgb(0);
    const float s = dot(w, x_axis) / (z * tan_x), t = dot(w, y_axis) / (z * tan_y);
    if (dark_outside && !(std::abs(s) <= 1 && std::abs(t) <= 1)) return Rgb(0);
    const Rgb v = eval_texture(*image, {0.5f * (s + 1), 0.5f * (t + 1)});
    return even_on_plane ? v * (1 / (z * z * z)) : v;
  }

  // The integral of the factor over the directions of the image (steradians times its mean
  // value), for a projector (dark outside): exact when even on the plane (the image's area
  // times its mean), and for a constant image otherwise (the solid angle of the pyramid
  // through the image's corners, 4 asin(sin a sin b) with tan a = tan_x, tan b = tan_y).
  Rgb projected_power_factor() const {
    const float area = 4 * tan_x * tan_y;
    const float solid_angle = 4 * std::asin(tan_x * tan_y / std::sqrt((1 + tan_x * tan_x) * (1 + tan_y * tan_y)));
    return texture_mean(*image) * (even_on_plane ? area : solid_angle);
  }
};

}  // namespace radiant
