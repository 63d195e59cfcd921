#pragma once
// What every renderer is asked, whichever it is: the image size, the threads, the seed and
// whether to show progress. Each renderer's options extend it (RasterOptions, TraceOptions,
// radiosity::DisplayOptions), so a front end fills these once. Long work stops early when
// util/interrupt.h's interrupt_requested() says so, in every renderer.

#include <cstdint>

namespace radiant {

struct RenderOptions {
  int width = 512;
  int height = 512;
  int threads = 0;         // worker threads; 0: every core
  std::uint64_t seed = 0;  // the same seed (and thread count) gives the same image
  bool progress = false;   // a progress bar on stderr, drawn only when stderr is a terminal
};

}  // namespace radiant
