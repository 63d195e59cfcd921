#pragma once
// Light from an environment at infinity, read from a latitude-longitude image (an HDR EXR):
// the whole sphere of directions, radiance per pixel. Sampled by a 2D piecewise-constant
// distribution over the pixels, weighted by luminance times sin(theta) (rows near the poles
// cover less solid angle), so bright regions such as the sun get the samples they deserve.
//
// Mapping (world y up): row 0 is the zenith, the bottom row the nadir; the image's centre
// column looks along -z, u grows towards +x. Direction w = (sin t sin p, cos t, -sin t cos p)
// with t = pi v and p = 2 pi (u - 1/2), rotated by `rotation` about +y.

#include <limits>
#include <vector>

#include "radiant/image/film.h"
#include "radiant/light/distant_light.h"
#include "radiant/light/light_sample.h"
#include "radiant/light/piecewise_constant.h"
#include "radiant/geometry/scene_bounds.h"

namespace radiant {

struct EnvironmentLight {
  Film image;            // linear radiance, W sr^-1 m^-2 per channel, after `scale`
  float rotation = 0;    // radians about +y; positive turns the map counter-clockwise seen from above
  Distribution2D distribution;
  SceneBounds bounds;    // set at scene load; only power() uses it

  // Takes the map (already scaled) and builds the sampling distribution.
  static EnvironmentLight from_image(Film image, float rotation_radians = 0);

  // Radiance arriving from world direction w: the pixel it falls in (no filtering, so that it
  // matches the piecewise-constant pdf exactly).
  Rgb le(Vec3 w) const;

  LightSample sample_li(Vec3 receiver, Vec3 receiver_normal, Vec2 u) const;
  float pdf_li(Vec3 receiver, Vec3 receiver_normal, Vec3 wi) const;

  // pi r^2 times the radiance integrated over the sphere of directions.
  Rgb power() const;
  bool is_delta() const { return false; }

  // n distant sources for the rasterizer: stratified samples of the distribution, each with
  // the irradiance L / (n pdf) of one Monte Carlo sample.
  std::vector<DistantLight> as_distant_lights(int n) const;

  // The map's coordinates of a direction and back ([0,1)^2; v = 0 at the zenith).
  Vec2 uv_of(Vec3 w) const;
  Vec3 direction_of(Vec2 uv) const;
};

}  // namespace radiant
