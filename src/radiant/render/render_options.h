#pragma once
// What every renderer is asked, whichever it is: the image size, the threads, the seed and
// whether to show progress. Each renderer's options extend it (RasterOptions, TraceOptions,
// radiosity::DisplayOptions), so a front end fills these once. A renderer ignores what it has
// no use for: the rasterizer is deterministic (no seed) and too quick to need a progress bar.
// The ray tracer's render loop and the radiosity solver stop early when util/interrupt.h's
// interrupt_requested() says so; the rasterizer and the radiosity display run to the end.

#include <cstdint>

namespace radiant {

// What any long computation is asked, image or not (the radiosity solver's SolveOptions too).
struct WorkOptions {
  int threads = 0;         // worker threads; 0: every core
  std::uint64_t seed = 0;  // the same seed (and thread count) gives the same result
  bool progress = false;   // a progress bar on stderr, drawn only when stderr is a terminal
};

struct RenderOptions : WorkOptions {
  int width = 512;
  int height = 512;
};

}  // namespace radiant
