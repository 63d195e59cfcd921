#pragma once
// Showing a radiosity solution (view-independent, per element) from the scene's camera.
//
//  * gouraud: vertex radiosities, the area-weighted average of the elements that meet at each
//    vertex, as radiance B / pi, rasterized by Radiant's rasterizer and interpolated across each
//    element (the classic look);
//  * flat: each element in its own constant radiance B / pi: the mesh made visible;
//  * gather: ray traced. At the first non-specular surface the pixel sees, direct lighting is
//    computed exactly (a shadow-ray sample of every light per camera sample), and indirect
//    light by a one-bounce final gather into the solution: BSDF-sampled rays that look up the
//    reflected radiosity of the surface they hit, (B - E) / pi interpolated from its vertices.
//    Emission is counted only by the direct term, reflection only by the gather, so nothing is
//    counted twice. Mirrors and glass are followed by tracing.

#include <vector>

#include "radiant/image/film.h"
#include "radiant/render/render_options.h"
#include "radiant/render/radiosity/elements.h"
#include "radiant/render/radiosity/solver.h"

namespace radiant::radiosity {

enum class DisplayMode { kGouraud, kFlat, kGather };

struct DisplayOptions : RenderOptions {
  int supersample = 2;   // gouraud/flat: N x N samples per pixel
  int spp = 4;           // gather: camera samples per pixel
  int gather_rays = 16;  // gather: final-gather rays per camera sample
  int max_depth = 16;    // gather: specular bounces
};

// `radiosity` has one value per element (usually Solution::displayed()).
Film render_elements(const Elements& elements, const std::vector<Rgb>& radiosity, DisplayMode mode,
                     const DisplayOptions& options);
Film render_gather(const Elements& elements, const std::vector<Rgb>& radiosity, const DisplayOptions& options);

inline Film render(const Elements& elements, const Solution& solution, DisplayMode mode, const DisplayOptions& options) {
  const std::vector<Rgb> b = solution.displayed(elements);
  return mode == DisplayMode::kGather ? render_gather(elements, b, options) : render_elements(elements, b, mode, options);
}

}  // namespace radiant::radiosity
