// Exact repeats of triangles are left out of radiosity (repeated_triangles.h): with them in,
// ray-cast links count each copy as if alone and a triangle repeated often enough made the
// hierarchical solution diverge.

#include "radiant/render/radiosity/repeated_triangles.h"

#include <gtest/gtest.h>

#include "radiant/render/radiosity/solver.h"
#include "radiosity_test_scenes.h"

using namespace radiant;
using namespace radiant::radiosity;

TEST(RepeatedTriangles, RepeatsAreDroppedAndTheOtherFacingKept) {
  Scene s;
  const auto grey = test::add_material(s, Rgb(0.5f));
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}};  // vertex 3 repeats vertex 0's position
  m.triangles = {{0, 1, 2}, {1, 2, 0}, {3, 1, 2}, {0, 2, 1}, {0, 1, 2}};
  test::add_mesh(s, m, grey);
  test::add_mesh(s, m, grey);  // a second copy of the whole mesh
  EXPECT_EQ(drop_repeated_triangles(s), 3u + 5u) << "a rotation and an index-free repeat are repeats";
  ASSERT_EQ(s.meshes[0].triangles.size(), 2u);
  EXPECT_EQ(s.meshes[0].triangles[1], (std::array<std::uint32_t, 3>{0, 2, 1})) << "the other facing stays";
  EXPECT_EQ(s.meshes[0].face_material.size(), 2u);
  EXPECT_TRUE(s.meshes[1].triangles.empty());
}

// A closed box with a glowing face, a plate inside repeated 50 times: once the repeats are
// left out, the power is conserved (absorbed = emitted) and equals the single plate's solve.
TEST(RepeatedTriangles, WithoutTheRepeatsTheSolveIsTheSinglePlates) {
  auto scene = [](int copies) {
    Scene s = test::closed_cube(1, Rgb(0.5f));
    test::make_emitter(s, 3, Rgb(1));
    TriangleMesh plate = make_quad(Vec3(0.5f, 0.3f, 0.5f), {0.4f, 0.4f}, {0, 1, 0});
    const std::size_t n = plate.triangles.size();
    for (int c = 1; c < copies; ++c)
      for (std::size_t f = 0; f < n; ++f) plate.triangles.push_back(plate.triangles[f]);
    test::add_mesh(s, std::move(plate), 0);
    return s;
  };
  SolveOptions o;
  o.solver = SolverKind::kHierarchical;
  o.visibility_rays = 4;
  double plate[2] = {0, 0};
  for (int pass = 0; pass < 2; ++pass) {
    Scene s = scene(pass == 0 ? 1 : 50);
    EXPECT_EQ(drop_repeated_triangles(s), pass == 0 ? 0u : 49u * 2u);
    const Elements el = make_elements(s, {.element_size = 0.1f, .power_of_two = true});
    const Solution sol = solve(el, o);
    double sum = 0, area = 0;
    for (std::size_t i = 0; i < el.size(); ++i)
      if (el.elements[i].mesh == 6) sum += el.elements[i].area * sol.radiosity[i].g, area += el.elements[i].area;
    plate[pass] = sum / area;
  }
  EXPECT_GT(plate[0], 0.05);
  EXPECT_NEAR(plate[1], plate[0], 1e-6 * plate[0]);
}
