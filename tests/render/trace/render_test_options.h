#pragma once
// The options and measures the render tests of closed-form scenes share: direct lighting with
// a box filter in the ray tracer (each pixel averages its own area, so a uniformly lit surface
// gives its exact radiance), the rasterizer at a square size, and a film's mean channel.

#include "radiant/image/film.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/trace/trace_renderer.h"

namespace radiant::test {

inline trace::TraceOptions direct_box_options(int width, int height, int spp) {
  trace::TraceOptions o;
  o.width = width;
  o.height = height;
  o.spp = spp;
  o.filter = trace::FilterKind::kBox;
  o.integrator.kind = trace::IntegratorKind::kDirect;
  o.progress = false;
  return o;
}
inline trace::TraceOptions direct_box_options(int size, int spp) { return direct_box_options(size, size, spp); }

inline raster::RasterOptions raster_options(int size, ShadingMode shading = ShadingMode::kPhong) {
  raster::RasterOptions r;
  r.width = r.height = size;
  r.shading = shading;
  r.progress = false;
  return r;
}

// The mean of one channel (&Rgb::r, &Rgb::g, &Rgb::b) over the film.
inline double mean_channel(const Film& f, float Rgb::*channel) {
  double sum = 0;
  for (const Rgb& p : f.pixels()) sum += p.*channel;
  return sum / double(f.pixels().size());
}
inline double mean_red(const Film& f) { return mean_channel(f, &Rgb::r); }
inline double mean_green(const Film& f) { return mean_channel(f, &Rgb::g); }

}  // namespace radiant::test
