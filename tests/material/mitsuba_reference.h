#pragma once
// The shape of Mitsuba's BSDF unit tests (src/bsdfs/tests/test_*.py), which pin pdf() and the
// red channel of f cos_i for a viewer at (1, 0, 1) (not normalised, as there) and 20 light
// directions at theta = k / 19 * 90 degrees in the x-z plane: a model matches them to 1e-5.

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/math/vec.h"

namespace radiant::test {

template <class Model>
void expect_mitsuba_reference_values(const Model& model, const double (&pdf_true)[20], const double (&eval_true)[20]) {
  const Vec3 wo{1, 0, 1};
  for (int k = 0; k < 20; ++k) {
    const double theta = k / 19.0 * (M_PI / 2);
    const Vec3 wi{float(std::sin(theta)), 0, float(std::cos(theta))};
    EXPECT_NEAR(model.pdf(wo, wi), pdf_true[k], 1e-8 + 1e-5 * pdf_true[k]) << k;
    EXPECT_NEAR(model.eval(wo, wi).r * wi.z, eval_true[k], 1e-8 + 1e-5 * eval_true[k]) << k;
  }
}

}  // namespace radiant::test
