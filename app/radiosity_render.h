#pragma once
// `radiant render --renderer radiosity`: its options and the run, kept apart from
// render_command.cpp so that file only hooks them in.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include "radiant/image/film.h"
#include "radiant/scene/scene.h"

namespace radiant::app {

struct RadiosityArgs {
  std::string display = "gouraud";
  float element_size = 0;
  std::size_t max_elements = 200000;
  std::string form_factors = "hemicube";
  std::string solver = "progressive";
  double convergence = 1e-3;
  int hemicube_resolution = 128;
  int visibility_rays = 8;
  int gather_rays = 16;
  int refine_passes = 0;          // adaptive subdivision passes
  double refine_threshold = 0.1;  // relative jump across an edge that splits
  int refine_levels = 4;          // splits below a patch
  std::string save_solution;  // write the solution here after solving
  std::string load_solution;  // use this solution instead of solving
};

void add_radiosity_options(CLI::App* render, RadiosityArgs& args);

// Settings the render command already parsed, shared with the other renderers.
struct RadiosityRun {
  int width = 512, height = 512;
  int supersample = 2;
  int spp = 4;
  int max_depth = 16;
  std::uint64_t seed = 0;
  int threads = 0;
  bool quiet = false;
};

// Meshes, solves and displays; `what` gets a one-line description for the summary.
Film render_radiosity(const Scene& scene, const RadiosityArgs& args, const RadiosityRun& run, std::string& what);

}  // namespace radiant::app
