#pragma once
// What `radiant render` was told, as parsed, before it becomes options of one renderer.
// Optional values default to the scene's own render settings.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace radiant::app {

struct RasterArgs {
  int supersample = 2;
  std::string sample_shading = "off";  // multisampling
  int light_samples = 16;  // also whitted's
  std::string shadows = "on";
  int shadow_map_resolution = 512;
};

struct TraceArgs {
  double time_limit = 0;
  std::string filter = "tent";
  std::string sampler = "sobol";
  std::string checkpoint;
  double checkpoint_interval = 30;
  bool resume = false;
};

struct RadiosityArgs {
  std::string display = "gouraud";
  float element_size = 0;
  std::size_t max_elements = 200000;
  std::string form_factors;  // hemicube or ray; empty: hemicube (and, with solver auto, no preference)
  std::string solver = "auto";
  double convergence = 1e-3;
  double link_tolerance = 0.01;   // hierarchical: link error / the receiver's irradiance
  int hemicube_resolution = 128;
  int visibility_rays = 8;
  int gather_rays = 16;
  int refine_passes = 0;          // adaptive subdivision passes
  double refine_threshold = 0.1;  // relative jump across an edge that splits
  int refine_levels = 4;          // splits below a patch
  std::string save_solution;      // write the solution here after solving
  std::string load_solution;      // use this solution instead of solving
};

struct RenderArgs {
  std::string scene = "cornell";
  std::optional<std::string> output;  // default: SCENE.png
  std::string renderer = "raster";
  std::optional<std::string> shading;
  std::optional<std::string> size;
  std::optional<float> exposure;
  std::optional<std::string> tonemap;  // clamp | aces
  std::vector<std::string> aovs;       // extra EXR layers: albedo, normal, depth, position, material
  std::optional<float> ambient;
  std::optional<int> spp;        // default: the scene's
  std::optional<int> max_depth;  // default: the scene's
  int threads = 0;
  std::uint64_t seed = 0;
  double max_memory_gib = 0;  // 0: three quarters of the machine's memory
  int texture_cache_mib = 0;  // most MiB of texture tiles in memory; 0: no limit
  bool quiet = false;
  bool flat_normals = false;
  bool confine_to_scene_dir = false;  // refuse files outside the scene's folder
  RasterArgs raster;
  TraceArgs trace;
  RadiosityArgs radiosity;
};

}  // namespace radiant::app
