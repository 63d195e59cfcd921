#include "radiant/scene/builtin_scenes.h"

#include <string_view>

#include "radiant/scene/scene_loader.h"

namespace radiant {

namespace {

struct BuiltinScene {
  std::string_view name;
  std::string_view json;
};

// The measured Cornell box (Cornell Program of Computer Graphics data, as in Mitsuba's cbox
// scene): millimetre-like units, the red wall at x ~ 552 on the left of the image, the light
// 0.5 below the ceiling facing down, Mitsuba's RGB emission. Every wall faces the interior.
constexpr std::string_view kCornell = R"json({
  "camera": {"position": [278, 273, -800], "look_at": [278, 273, -799], "up": [0, 1, 0],
             "fov": 39.3077, "near": 10, "far": 2800},
  "render": {"width": 512, "height": 512, "shading": "phong"},
  "materials": {
    "white": {"type": "lambert", "albedo": [0.725, 0.71, 0.68]},
    "red":   {"type": "lambert", "albedo": [0.63, 0.065, 0.05]},
    "green": {"type": "lambert", "albedo": [0.14, 0.45, 0.091]},
    "light": {"type": "lambert", "albedo": 0.78}
  },
  "objects": [
    {"name": "floor", "shape": "quad", "material": "white",
     "corners": [[552.8, 0, 0], [0, 0, 0], [0, 0, 559.2], [549.6, 0, 559.2]]},
    {"name": "ceiling", "shape": "quad", "material": "white",
     "corners": [[556, 548.8, 0], [556, 548.8, 559.2], [0, 548.8, 559.2], [0, 548.8, 0]]},
    {"name": "back wall", "shape": "quad", "material": "white",
     "corners": [[549.6, 0, 559.2], [0, 0, 559.2], [0, 548.8, 559.2], [556, 548.8, 559.2]]},
    {"name": "green wall", "shape": "quad", "material": "green",
     "corners": [[0, 0, 559.2], [0, 0, 0], [0, 548.8, 0], [0, 548.8, 559.2]]},
    {"name": "red wall", "shape": "quad", "material": "red",
     "corners": [[552.8, 0, 0], [549.6, 0, 559.2], [556, 548.8, 559.2], [556, 548.8, 0]]},
    {"name": "short block", "shape": "triangles", "material": "white",
     "positions": [[130, 165, 65], [82, 165, 225], [240, 165, 272], [290, 165, 114],
                   [290, 0, 114], [290, 165, 114], [240, 165, 272], [240, 0, 272],
                   [130, 0, 65], [130, 165, 65], [290, 165, 114], [290, 0, 114],
                   [82, 0, 225], [82, 165, 225], [130, 165, 65], [130, 0, 65],
                   [240, 0, 272], [240, 165, 272], [82, 165, 225], [82, 0, 225],
                   [290, 0, 114], [240, 0, 272], [82, 0, 225], [130, 0, 65]],
     "indices": [[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7], [8, 9, 10], [8, 10, 11], [12, 13, 14], [12, 14, 15], [16, 17, 18], [16, 18, 19], [20, 21, 22], [20, 22, 23]]},
    {"name": "tall block", "shape": "triangles", "material": "white",
     "positions": [[423, 330, 247], [265, 330, 296], [314, 330, 456], [472, 330, 406],
                   [423, 0, 247], [423, 330, 247], [472, 330, 406], [472, 0, 406],
                   [472, 0, 406], [472, 330, 406], [314, 330, 456], [314, 0, 456],
                   [314, 0, 456], [314, 330, 456], [265, 330, 296], [265, 0, 296],
                   [265, 0, 296], [265, 330, 296], [423, 330, 247], [423, 0, 247],
                   [472, 0, 406], [314, 0, 456], [265, 0, 296], [423, 0, 247]],
     "indices": [[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7], [8, 9, 10], [8, 10, 11], [12, 13, 14], [12, 14, 15], [16, 17, 18], [16, 18, 19], [20, 21, 22], [20, 22, 23]]},
    {"name": "light", "shape": "quad", "material": "light", "emission": [18.387, 10.9873, 2.75357],
     "corners": [[343, 548.3, 227], [343, 548.3, 332], [213, 548.3, 332], [213, 548.3, 227]]}
  ]
})json";

// Flat vs Gouraud vs Phong shading: a coarse and a fine sphere of the same glossy plastic,
// a strong key light up-left-front for a sharp highlight and a weak distant fill from the right.
constexpr std::string_view kShading = R"json({
  "camera": {"position": [0, 2.2, 7], "look_at": [0, 0.9, 0], "up": [0, 1, 0], "fov": 30, "near": 0.1, "far": 100},
  "render": {"width": 800, "height": 400, "shading": "phong", "ambient": 0.03},
  "materials": {
    "red plastic":  {"type": "phong", "kd": [0.6, 0.1, 0.1], "ks": 0.3, "exponent": 60, "lobe": "blinn"},
    "blue plastic": {"type": "phong", "kd": [0.1, 0.2, 0.6], "ks": 0.3, "exponent": 60, "lobe": "blinn"},
    "dark floor":   {"type": "lambert", "albedo": 0.2}
  },
  "lights": [
    {"type": "point", "position": [-4, 6, 5], "intensity": 200},
    {"type": "distant", "direction": [-0.6, -0.5, -0.6], "irradiance": 0.4}
  ],
  "objects": [
    {"name": "low-poly sphere", "shape": "sphere", "center": [-1.25, 1, 0], "radius": 1,
     "kind": "uv", "resolution": 12, "material": "red plastic"},
    {"name": "smooth sphere", "shape": "sphere", "center": [1.25, 1, 0], "radius": 1,
     "kind": "uv", "resolution": 128, "material": "blue plastic"},
    {"name": "floor", "shape": "quad", "center": [0, 0, 0], "size": 14, "normal": [0, 1, 0],
     "material": "dark floor"}
  ]
})json";

constexpr BuiltinScene kScenes[] = {{"cornell", kCornell}, {"shading", kShading}};

}  // namespace

std::vector<std::string> builtin_scene_names() {
  std::vector<std::string> names;
  for (const auto& s : kScenes) names.emplace_back(s.name);
  return names;
}

std::string builtin_scene_json(const std::string& name) {
  for (const auto& s : kScenes)
    if (s.name == name) return std::string(s.json) + "\n";
  return {};
}

std::optional<Scene> builtin_scene(const std::string& name) {
  const std::string json = builtin_scene_json(name);
  if (json.empty()) return std::nullopt;
  // Built-ins name no mesh files, so no base directory is needed.
  return load_scene_json(json, "builtin:" + name, "");
}

}  // namespace radiant
