// The render loop as a long job: determinism, checkpoints, interruption and resumption.

#include "radiant/render/trace/trace_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "radiant/import/builtin_scenes.h"
#include "radiant/render/trace/accumulator.h"
#include "radiant/util/interrupt.h"

using namespace radiant;

namespace {

trace::TraceOptions small(int spp) {
  trace::TraceOptions o;
  o.width = 32;
  o.height = 24;
  o.spp = spp;
  o.progress = false;
  o.seed = 5;
  return o;
}

void expect_identical(const Film& a, const Film& b) {
  ASSERT_EQ(a.pixels().size(), b.pixels().size());
  for (std::size_t i = 0; i < a.pixels().size(); ++i) ASSERT_EQ(a.pixels()[i], b.pixels()[i]) << "pixel " << i;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))).string();
}

}  // namespace

TEST(RenderLoop, SameSeedSameImageForAnyThreadCount) {
  const Scene cornell = *builtin_scene("cornell");
  trace::TraceOptions o = small(8);
  o.threads = 1;
  const Film one = trace::render(cornell, o);
  o.threads = 2;
  expect_identical(one, trace::render(cornell, o));
  o.seed = 6;
  const Film other = trace::render(cornell, o);
  EXPECT_NE(one.pixels()[300], other.pixels()[300]);  // a different seed is a different image
}

TEST(RenderLoop, ResumingFromACheckpointGivesTheUninterruptedImage) {
  const Scene cornell = *builtin_scene("cornell");
  const std::string checkpoint = temp_path("radiant-checkpoint");
  trace::TraceOptions o = small(4);
  o.checkpoint = checkpoint;
  trace::render(cornell, o);
  ASSERT_TRUE(std::filesystem::exists(checkpoint));
  o.spp = 12;
  o.resume = true;
  trace::TraceReport report;
  const Film resumed = trace::render(cornell, o, &report);
  EXPECT_EQ(report.samples, 32u * 24u * 12u);
  trace::TraceOptions fresh = small(12);
  expect_identical(resumed, trace::render(cornell, fresh));
  std::filesystem::remove(checkpoint);
}

TEST(RenderLoop, ACheckpointForAnotherRenderIsRefused) {
  const Scene cornell = *builtin_scene("cornell");
  const std::string checkpoint = temp_path("radiant-checkpoint-other");
  trace::TraceOptions o = small(2);
  o.checkpoint = checkpoint;
  trace::render(cornell, o);
  o.resume = true;
  o.seed = 6;  // another seed: resuming would mix two sample sequences
  EXPECT_THROW(trace::render(cornell, o), std::runtime_error);
  std::filesystem::remove(checkpoint);
}

TEST(RenderLoop, AnInterruptedRenderKeepsWhatItHasAndResumesToTheSameImage) {
  const Scene cornell = *builtin_scene("cornell");
  const std::string checkpoint = temp_path("radiant-checkpoint-interrupt");
  // Far more samples than 200 ms can reach; the resumed render then stops at a count above
  // what the interrupted one reached, whatever the machine's speed.
  trace::TraceOptions o = small(4096);
  o.width = 128;
  o.height = 96;
  o.checkpoint = checkpoint;
  clear_interrupt();
  std::thread stopper([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    request_interrupt();
  });
  trace::TraceReport report;
  const Film partial = trace::render(cornell, o, &report);
  stopper.join();
  clear_interrupt();
  EXPECT_TRUE(report.interrupted);
  EXPECT_GT(report.samples, 0u);
  EXPECT_LT(report.samples, 128u * 96u * 4096u);
  // What the partial image must be: each pixel the mean of the samples it got. A sample is
  // fixed by its pixel, index and seed, so a pixel that got k samples equals that pixel of an
  // uninterrupted render at k spp, bit for bit. The counts are in the checkpoint written on
  // stopping (after the 8-byte magic comes the render's fingerprint, which load() asks for).
  std::uint64_t fingerprint = 0;
  {
    std::ifstream in(checkpoint, std::ios::binary);
    in.seekg(8);
    in.read(reinterpret_cast<char*>(&fingerprint), sizeof fingerprint);
    ASSERT_TRUE(in) << checkpoint;
  }
  const trace::Accumulator stopped = trace::Accumulator::load(checkpoint, fingerprint, 128, 96);
  EXPECT_EQ(stopped.total_samples(), report.samples);
  std::map<std::uint32_t, Film> uninterrupted;  // by sample count
  for (std::size_t i = 0; i < partial.pixels().size(); ++i) {
    const std::uint32_t k = stopped.count(i);
    ASSERT_GT(k, 0u) << "pixel " << i << " has no sample";  // the first pass covers every pixel
    if (!uninterrupted.contains(k)) {
      trace::TraceOptions at_k = o;
      at_k.spp = int(k);
      at_k.checkpoint.clear();
      uninterrupted.emplace(k, trace::render(cornell, at_k));
    }
    ASSERT_TRUE(partial.pixels()[i].is_finite()) << "pixel " << i;
    ASSERT_EQ(partial.pixels()[i], uninterrupted.at(k).pixels()[i]) << "pixel " << i << ", " << k << " samples";
  }
  // Passes double the count and stop between tiles, so at most two counts, k and 2k.
  EXPECT_LE(uninterrupted.size(), 2u);
  if (uninterrupted.size() == 2) {
    EXPECT_EQ(uninterrupted.rbegin()->first, 2 * uninterrupted.begin()->first);
  }

  // Finish at a modest count and compare with a render that was never stopped. Passes double,
  // so no pixel has more than twice the mean count (+1): four times the mean is out of reach.
  const std::uint64_t mean = report.samples / (128u * 96u) + 1;
  o.spp = int(std::max<std::uint64_t>(64, 4 * mean));
  o.resume = true;
  const Film resumed = trace::render(cornell, o);
  trace::TraceOptions fresh = o;
  fresh.resume = false;
  fresh.checkpoint.clear();
  expect_identical(resumed, trace::render(cornell, fresh));
  std::filesystem::remove(checkpoint);
}

TEST(RenderLoop, ATimeBudgetStopsTheRender) {
  // spp 0 with a time limit renders until the limit. The loop checks the clock before each
  // tile, so it never stops before the limit, and after it finishes only the tiles already
  // started: at most one pass, and a pass (doubling the count) costs about what all before it
  // did, so it ends by about twice the limit. 0.25 s more covers building the scene and a
  // loaded machine. Were the limit ignored it would never stop: a watchdog interrupts it at
  // 5 s (the test then fails on the time and on `interrupted`).
  const Scene cornell = *builtin_scene("cornell");
  trace::TraceOptions o = small(0);
  o.time_limit = 0.3;
  trace::TraceReport report;
  clear_interrupt();
  std::atomic<bool> returned{false};
  std::thread watchdog([&] {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!returned && std::chrono::steady_clock::now() < give_up) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!returned) request_interrupt();
  });
  const auto start = std::chrono::steady_clock::now();
  const Film image = trace::render(cornell, o, &report);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  returned = true;
  watchdog.join();
  const bool interrupted = interrupt_requested();
  clear_interrupt();
  EXPECT_FALSE(interrupted) << "the watchdog had to stop it";
  EXPECT_FALSE(report.interrupted);
  EXPECT_GE(seconds, o.time_limit);
  EXPECT_LE(seconds, 2 * o.time_limit + 0.25);
  EXPECT_GE(report.seconds, o.time_limit);
  EXPECT_LE(report.seconds, seconds);
  EXPECT_GT(report.samples, 32u * 24u);  // more than one pass
  for (const Rgb& p : image.pixels()) ASSERT_TRUE(p.is_finite());
}
