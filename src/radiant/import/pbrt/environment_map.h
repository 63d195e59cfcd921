#pragma once
// pbrt-v4's image infinite lights: their maps are square images in the equal-area
// octahedral parameterisation (Clarberg 2008), in the light's own frame. Radiant's
// environment light takes latitude-longitude maps in world space, so the map is resampled
// once at import, with the light's transform (and the camera's mirroring) applied.

#include "radiant/image/film.h"
#include "radiant/math/transform.h"

namespace radiant {

// The square's coordinates ([0,1]^2, (0, 0) the first texel's corner, rows from the top) of
// unit direction d, and back: pbrt-v4's EqualAreaSphereToSquare and its inverse.
Vec2 equal_area_square_of(Vec3 d);
Vec3 equal_area_direction_of(Vec2 uv);

// The latitude-longitude map (environment_light.h's mapping) of a square equal-area map, each
// pixel a bilinear lookup at its centre's direction; `light_from_world` takes Radiant's world
// directions to the map's frame. The result is 2n x n for an n x n square.
Film lat_long_from_equal_area(const Film& square, const Transform& light_from_world);

// pbrt-v3's maps ("mapname"): latitude-longitude with +z up in the light's frame, u = phi /
// 2 pi (phi = atan2(y, x) in [0, 2 pi)), v = theta / pi from the top row. The coordinates of
// unit direction d, and the map resampled as above (2 max(h, 64) x max(h, 64)).
Vec2 pbrt_v3_lat_long_of(Vec3 d);
Film lat_long_from_pbrt_v3(const Film& map, const Transform& light_from_world);

}  // namespace radiant
