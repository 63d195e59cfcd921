// The render loop as a long job: determinism, checkpoints, interruption and resumption.

#include "radiant/trace/trace_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "radiant/scene/builtin_scenes.h"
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
  double sum = 0;
  for (const Rgb& p : partial.pixels()) {
    ASSERT_TRUE(p.is_finite());
    sum += p.r;
  }
  EXPECT_GT(sum, 0);  // a real (noisy) image, not an empty one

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
  const Scene cornell = *builtin_scene("cornell");
  trace::TraceOptions o = small(0);
  o.time_limit = 0.3;
  trace::TraceReport report;
  const auto start = std::chrono::steady_clock::now();
  trace::render(cornell, o, &report);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 3.0);
  EXPECT_GT(report.samples, 32u * 24u);  // more than one pass
}
