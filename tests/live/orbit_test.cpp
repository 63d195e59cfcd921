// The viewer's camera moves keep what they promise: orbiting keeps the distance and the point
// looked at, a full turn comes back, the pitch stops short of the pole; dolly and pan.

#include "radiant/live/orbit.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radiant;

namespace {

void expect_near(Vec3 a, Vec3 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

Camera camera() {
  Camera c;
  c.position = {0, 1, 5};
  c.look_at = {0, 1, 0};
  return c;
}

}  // namespace

TEST(Orbit, YawTurnsTheEyeAboutTheUpAxisKeepingItsDistance) {
  const Camera c = live::orbit(camera(), radians(90.0f), 0);
  expect_near(c.position, {5, 1, 0}, 1e-5f);  // a quarter turn, counter-clockwise seen from above
  EXPECT_EQ(c.look_at, camera().look_at);
  Camera round = camera();
  for (int k = 0; k < 36; ++k) round = live::orbit(round, radians(10.0f), 0);
  expect_near(round.position, camera().position, 1e-4f);
}

TEST(Orbit, PitchRaisesTheEyeAndStopsShortOfThePole) {
  const Camera up = live::orbit(camera(), 0, radians(30.0f));
  EXPECT_NEAR(length(up.position - up.look_at), 5, 1e-5f);
  EXPECT_NEAR(up.position.y - 1, 5 * std::sin(radians(30.0f)), 1e-5f);
  const Camera top = live::orbit(camera(), 0, radians(200.0f));
  EXPECT_NEAR(std::asin((top.position.y - 1) / 5), radians(89.0f), 1e-4f);
  EXPECT_GT(top.position.z, 0) << "the eye went over the pole";
}

TEST(Orbit, DollyAndPan) {
  const Camera near = live::dolly(camera(), 0.2f);
  expect_near(near.position, {0, 1, 4}, 1e-5f);
  EXPECT_GT(live::dolly(camera(), 5).position.z, 0) << "the eye never reaches the point";
  Camera c = camera();
  for (int k = 0; k < 200; ++k) c = live::dolly(c, 0.99f);
  EXPECT_GE(length(c.position - c.look_at), 1e-4f) << "dollied onto the point";
  EXPECT_LT(length(c.position - c.look_at), 1e-3f) << "it did come near";
  const Camera moved = live::pan(camera(), 0.1f, -0.2f);
  expect_near(moved.position - camera().position, {0.5f, -1, 0}, 1e-5f);
  expect_near(moved.look_at - camera().look_at, {0.5f, -1, 0}, 1e-5f);
}
