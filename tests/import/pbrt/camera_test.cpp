// pbrt-v4 cameras other than the pinhole: "orthographic" with its screen window, and the thin
// lens of "lensradius" and "focaldistance".

#include <gtest/gtest.h>

#include <string>

#include "radiant/import/pbrt/importer.h"
#include "radiant/scene/scene_error.h"

namespace radiant {
namespace {

PbrtImport import(const std::string& text) { return import_pbrt(text, "test.pbrt", ""); }

const std::string kUnitTriangle =
    "Shape \"trianglemesh\" \"point3 P\" [1 0 0  0 1 0  0 0 1] \"integer indices\" [0 1 2]\n";

TEST(PbrtCamera, OrthographicAndThinLens) {
  const auto ortho = import("Scale -1 1 1\nFilm \"rgb\" \"integer xresolution\" 200 \"integer yresolution\" 100\n"
                            "Camera \"orthographic\"\nWorldBegin\n" + kUnitTriangle);
  EXPECT_TRUE(ortho.scene.camera.orthographic());
  EXPECT_EQ(ortho.scene.camera.ortho_height, 2);  // [-1, 1] on the shorter side
  const auto tall = import("Scale -1 1 1\nFilm \"rgb\" \"integer xresolution\" 100 \"integer yresolution\" 200\n"
                           "Camera \"orthographic\"\nWorldBegin\n" + kUnitTriangle);
  EXPECT_EQ(tall.scene.camera.ortho_height, 4);
  const auto window = import("Scale -1 1 1\nCamera \"orthographic\" \"float screenwindow\" [-3 3 -1.5 1.5]\nWorldBegin\n" +
                             kUnitTriangle);
  EXPECT_EQ(window.scene.camera.ortho_height, 3);
  const auto lens = import("Scale -1 1 1\nCamera \"perspective\" \"float lensradius\" 0.1 \"float focaldistance\" 7\n"
                           "WorldBegin\n" + kUnitTriangle);
  EXPECT_FALSE(lens.scene.camera.orthographic());
  EXPECT_FLOAT_EQ(lens.scene.camera.lens_radius, 0.1f);
  EXPECT_FLOAT_EQ(lens.scene.camera.focal_plane_distance(), 7);
  EXPECT_TRUE(lens.report.empty()) << lens.report.warnings()[0];
  EXPECT_THROW(import("Camera \"perspective\" \"float lensradius\" -1\nWorldBegin\n" + kUnitTriangle), SceneError);
}

}  // namespace
}  // namespace radiant
