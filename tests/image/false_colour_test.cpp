// The false-colour ramp and the two views built on it.

#include "radiant/image/false_colour.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radiant;

TEST(FalseColour, TheRampRunsBlueGreenRedAndClamps) {
  EXPECT_EQ(false_colour(0), Rgb(0, 0, 1));
  EXPECT_EQ(false_colour(0.5f), Rgb(0.5f, 1, 0));
  EXPECT_EQ(false_colour(1), Rgb(1, 0, 0));
  EXPECT_EQ(false_colour(-3), false_colour(0));
  EXPECT_EQ(false_colour(7), false_colour(1));
  EXPECT_EQ(false_colour(std::nanf("")), false_colour(0));
  // Red rises and blue falls all the way.
  for (float t = 0.01f; t <= 1; t += 0.01f) {
    EXPECT_GE(false_colour(t).r, false_colour(t - 0.01f).r);
    EXPECT_LE(false_colour(t).b, false_colour(t - 0.01f).b);
  }
}

TEST(FalseColour, LuminanceOnALogarithmicRamp) {
  Film f(4, 1);
  f.at(0, 0) = Rgb(0.001f), f.at(1, 0) = Rgb(0.1f), f.at(2, 0) = Rgb(10), f.at(3, 0) = Rgb(0);
  const Film c = false_colour_luminance(f, 0.001f, 10);
  EXPECT_EQ(c.at(0, 0), false_colour(0));
  EXPECT_NEAR(c.at(1, 0).g, false_colour(0.5f).g, 1e-5f);  // 0.1 is halfway in decades
  EXPECT_NEAR(c.at(1, 0).r, false_colour(0.5f).r, 1e-5f);
  EXPECT_EQ(c.at(2, 0), false_colour(1));
  EXPECT_EQ(c.at(3, 0), false_colour(0));
}

TEST(FalseColour, DifferenceScaledByItsLargest) {
  Film a(3, 1), b(3, 1);
  a.at(0, 0) = Rgb(1), b.at(0, 0) = Rgb(1);
  a.at(1, 0) = Rgb(0.5f), b.at(1, 0) = Rgb(1);
  a.at(2, 0) = Rgb(2), b.at(2, 0) = Rgb(1);
  const Film d = false_colour_difference(a, b);
  EXPECT_EQ(d.at(0, 0), false_colour(0));
  EXPECT_NEAR(d.at(1, 0).g, false_colour(0.5f).g, 1e-5f);
  EXPECT_EQ(d.at(2, 0), false_colour(1));
  EXPECT_THROW(false_colour_difference(a, Film(2, 1)), std::invalid_argument);
}
