// Mitsuba <transform> steps and their composition, against matrices worked out by hand.

#include <gtest/gtest.h>

#include "radiant/import/mitsuba/transform.h"
#include "radiant/import/mitsuba/xml.h"
#include "radiant/scene/scene_error.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

Transform transform_of(const std::string& steps) {
  const MitsubaDocument d =
      read_mitsuba_document("<scene version=\"3.0.0\"><transform name=\"to_world\">" + steps + "</transform></scene>",
                            "t.xml", "");
  return parse_mitsuba_transform(d.root.children.at(0));
}

void expect_matrix(const Transform& t, const float (&expected)[16], float tol = 1e-5f) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(t.matrix().m[r][c], expected[r * 4 + c], tol) << r << "," << c;
}

TEST(MitsubaTransform, StepsApplyInDocumentOrder) {
  // Scale by 2, then turn 90 degrees about +y (x -> -z, z -> x), then move by (1, 2, 3):
  // M = T R S = [[0, 0, 2, 1], [0, 2, 0, 2], [-2, 0, 0, 3], [0, 0, 0, 1]].
  const Transform t = transform_of(R"(<scale value="2"/><rotate y="1" angle="90"/><translate x="1" y="2" z="3"/>)");
  expect_matrix(t, {0, 0, 2, 1, 0, 2, 0, 2, -2, 0, 0, 3, 0, 0, 0, 1});
  test::expect_near(t.point({1, 0, 0}), {1, 2, 1});
  // The other order: translate first, then scale doubles the offset too.
  const Transform u = transform_of(R"(<translate value="1, 0, 0"/><scale x="3" y="1" z="1"/>)");
  test::expect_near(u.point({0, 0, 0}), {3, 0, 0});
}

TEST(MitsubaTransform, MatrixIsRowMajor) {
  const Transform t = transform_of(R"(<matrix value="1 0 0 5  0 1 0 6  0 0 1 7  0 0 0 1"/>)");
  test::expect_near(t.point({0, 0, 0}), {5, 6, 7});
  const Transform r = transform_of(R"(<matrix value="0 -1 0 0, 1 0 0 0, 0 0 1 0, 0 0 0 1"/>)");
  test::expect_near(r.point({1, 0, 0}), {0, 1, 0});  // x -> y: a quarter turn about +z
}

TEST(MitsubaTransform, RotateAxisFromValueOrAttributes) {
  const Transform a = transform_of(R"(<rotate value="0, 0, 2" angle="90"/>)");
  test::expect_near(a.point({1, 0, 0}), {0, 1, 0});
  const Transform b = transform_of(R"(<rotate x="1" angle="-90"/>)");
  test::expect_near(b.point({0, 1, 0}), {0, 0, -1});
}

TEST(MitsubaTransform, LookAtFrameHasLeftUpForward) {
  // Looking along +x with +y up: forward (1,0,0), left = up x forward = (0,0,-1), up' = (0,1,0).
  const Transform t = transform_of(R"(<lookat origin="1, 2, 3" target="5, 2, 3" up="0, 10, 0"/>)");
  expect_matrix(t, {0, 0, 1, 1, 0, 1, 0, 2, -1, 0, 0, 3, 0, 0, 0, 1});
  EXPECT_FALSE(t.swaps_handedness());
}

TEST(MitsubaTransform, BadStepsAreErrors) {
  EXPECT_THROW(transform_of(R"(<scale value="0"/>)"), SceneError);  // singular
  EXPECT_THROW(transform_of(R"(<matrix value="1 0 0"/>)"), SceneError);
  EXPECT_THROW(transform_of(R"(<matrix value="1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1"/>)"), SceneError);  // projective
  EXPECT_THROW(transform_of(R"(<rotate angle="30"/>)"), SceneError);  // no axis
  EXPECT_THROW(transform_of(R"(<lookat origin="0,0,0" target="0,1,0" up="0,1,0"/>)"), SceneError);
  EXPECT_THROW(transform_of(R"(<skew value="1"/>)"), SceneError);
  EXPECT_THROW(transform_of(R"(<scale value="1e30"/><scale value="1e30"/>)"), SceneError);  // overflows float
  try {
    transform_of("<translate x=\"1\"/>\n<rotate y=\"1\"/>");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("t.xml:2:1: <rotate>", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace radiant
