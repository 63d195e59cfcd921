#pragma once
// Scripted sessions of `radiant view --script FILE`, for tests and demonstrations: one action
// a line, run in order, each between two window frames, as if the user had done it.
//   renderer raster|whitted|direct|path   shading flat|gouraud|phong   shadows on|off
//   spp N            exposure EV          tonemap clamp|aces
//   orbit YAW PITCH  (degrees)            dolly FACTOR                 pan RIGHT UP
//   albedo MATERIAL R G B                 (a Lambertian material's reflectance)
//   split off|raster|whitted|direct|path  (a second renderer right of the wipe)   wipe F (0 to 1)
//   show image|luminance|difference       reference (the image shown now, for the difference)
//   wait             (until the render of what was asked is complete, and shown)
//   save FILE        (the image, as `radiant render` writes it)
//   screenshot FILE  (the window, controls and all, as a PNG)
//   sleep SECONDS    (the window goes on meanwhile: a changed scene file is reloaded)
//   quit
// Blank lines and lines starting with # are skipped.

#include <string>
#include <vector>

namespace radiant::app {

struct ViewAction {
  std::string verb;
  std::vector<std::string> words;  // the rest of the line
  int line = 0;
};

// Throws std::invalid_argument naming the file and line for an unknown verb or a wrong count.
std::vector<ViewAction> read_view_script(const std::string& path);

}  // namespace radiant::app
