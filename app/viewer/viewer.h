#pragma once
// `radiant view`: a window that shows one scene as any renderer draws it, live. The window
// (GLFW), its controls (Dear ImGui) and OpenGL only show the image; Radiant's own renderers
// draw it on worker threads (live/live_render.h), so the window never waits for a render.

#include <functional>
#include <string>

#include "radiant/image/tonemap.h"
#include "radiant/live/live_render.h"
#include "radiant/scene/scene.h"

namespace radiant::app {

struct ViewerOptions {
  std::string title;      // the scene's name
  live::View view;        // the first frame's renderer, size and threads
  float exposure = 0;     // stops
  ToneCurve tone_curve = ToneCurve::kClamp;
  std::string script;     // view_script.h; empty: an interactive session
  // The scene's file, reloaded when it changes on disk (the camera stays where the user put
  // it); empty for a built-in scene. `reload` reads it as the command did.
  std::string scene_file;
  std::function<Scene(const std::string&)> reload;
};

// Runs until the window closes (or the script quits); 0. Throws std::runtime_error when no
// window can be opened (no display).
int run_viewer(Scene scene, const ViewerOptions& options);

}  // namespace radiant::app
