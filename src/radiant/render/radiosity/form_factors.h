#pragma once
// Form factors between elements, two ways (selectable, so they can be compared):
//
//  * ray cast (Wallace et al. 1989, with the analytic kernel of Baum et al. 1989): from a point
//    (the receiving element's centroid) to a polygon (the other element), the unoccluded factor
//    is Lambert's contour integral
//        F = 1/(2 pi) sum_i  gamma_i  n . (R_i x R_i+1) / |R_i x R_i+1|,
//    R_i the vectors to the polygon's vertices and gamma_i the angle between R_i and R_i+1, with
//    the polygon first clipped to the hemisphere above the point. Visibility is the fraction of
//    shadow rays (Embree) to random points of the polygon that arrive;
//  * hemicube (Cohen & Greenberg 1985): the scene is rasterized by Radiant's rasterizer onto
//    the five faces of a unit half cube over the element's centroid, with a random turn about
//    the normal against aliasing, and each pixel adds its delta form factor to the element it
//    sees: top face dA / (pi (x^2 + y^2 + 1)^2), side faces z dA / (pi (y^2 + z^2 + 1)^2).
//
// Both treat elements as one-sided: the factor to an element seen from behind is 0.

#include <cstdint>
#include <span>
#include <vector>

#include "radiant/math/rng.h"
#include "radiant/render/radiosity/elements.h"
#include "radiant/render/trace/embree_scene.h"

namespace radiant::radiosity {

// The unoccluded form factor from a differential area at p with unit normal n to the polygon
// (vertices in order, either winding), the part below p's tangent plane clipped away.
double point_to_polygon(Vec3 p, Vec3 n, std::span<const Vec3> polygon);

// Ray-cast element-to-element form factors with sampled visibility.
class RayCastFormFactors {
 public:
  // visibility_rays = 0: no occlusion test (every pair sees each other).
  RayCastFormFactors(const Elements& elements, const trace::EmbreeScene& accel, int visibility_rays);
  // F from element `from` (at its centroid) to element `to`, or to a patch.
  float operator()(std::uint32_t from, std::uint32_t to, Rng& rng) const;
  float operator()(std::uint32_t from, const Patch& to, Rng& rng) const;
  // The unoccluded part alone.
  float unoccluded(std::uint32_t from, std::uint32_t to) const;
  float unoccluded(std::uint32_t from, const Patch& to) const;

 private:
  const Elements& elements_;
  const trace::EmbreeScene& accel_;
  int visibility_rays_;
};

// Hemicube form factors at a given resolution (pixels along the top face's side; even).
class Hemicube {
 public:
  explicit Hemicube(int resolution);
  int resolution() const { return resolution_; }
  // The delta form factors, row-major from the top-left pixel: the top face (R x R) and one
  // side face (R wide, R/2 high, the horizon at the bottom).
  const std::vector<float>& top() const { return top_; }
  const std::vector<float>& side() const { return side_; }
  // Sum of all delta form factors (top + 4 sides); 1 up to discretisation.
  double total() const;

  // Form factors from element i to every element, written into row (resized to the element
  // count; F_ii = 0). `turn` (radians) rotates the hemicube about the normal.
  void row(const Elements& elements, std::uint32_t i, float turn, std::vector<float>& row) const;
  // The same from a patch's centroid (its own elements lie in its plane: 0 up to round-off).
  void row(const Elements& elements, const Patch& from, float turn, std::vector<float>& row) const;

 private:
  int resolution_;
  std::vector<float> top_, side_;
};

}  // namespace radiant::radiosity
