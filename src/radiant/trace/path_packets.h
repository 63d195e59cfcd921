#pragma once
// The render loop of the path and direct integrators: a tile's samples run as a packet of
// EmbreeScene::kPacket paths in lock-step, one vertex per step. Each step traces the packet's
// rays with one Embree packet query, advances every path (scalar code, but independent paths,
// so the CPU overlaps their latencies), then traces the shadow rays of the step together.
// A path that ends hands its lane to the tile's next sample, so packets stay full.
//
// Why (bench/trace_bench, docs/BENCHMARKS.md): Embree's 16-wide queries trace Cornell-box
// shadow rays ~2x faster per ray than one-ray queries and bounce rays ~1.3x; the whole path
// tracer gains less (~4%), as Embree is only a third of its time.

#include <atomic>
#include <cstdint>

#include "radiant/trace/accumulator.h"
#include "radiant/trace/embree_scene.h"
#include "radiant/trace/integrator.h"
#include "radiant/trace/tile_samples.h"

namespace radiant::trace {

// Renders every sample of `tile` into acc; returns how many.
std::uint64_t render_paths(const Integrator& integrator, const EmbreeScene& accel, TileSamples& tile,
                           Accumulator& acc, std::atomic<std::uint64_t>& discarded);

}  // namespace radiant::trace
