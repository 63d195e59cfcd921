// kPicksLobe must be true for every model whose sample() reads u_lobe: the path tracer draws
// that number only then, and passes a constant otherwise, which would always pick the same
// lobe (a biased image, not just a noisier one).

#include <gtest/gtest.h>

#include "model_cases.h"

using namespace radiant;

namespace {

// Whether sample() answers differently for different u_lobe with everything else the same.
bool reads_lobe_number(const Bsdf& bsdf) {
  const Vec3 wos[] = {normalize(Vec3(0.3f, -0.2f, 0.9f)), normalize(Vec3(-0.8f, 0.1f, 0.2f)),
                      normalize(Vec3(0.1f, 0.4f, -0.7f))};  // the last from below, for glass
  for (const Vec3 wo : wos)
    for (float ux = 0.05f; ux < 1; ux += 0.3f)
      for (float uy = 0.05f; uy < 1; uy += 0.3f) {
        const BsdfSample a = sample(bsdf, wo, 0.02f, {ux, uy});
        for (float u_lobe : {0.3f, 0.6f, 0.98f}) {
          const BsdfSample b = sample(bsdf, wo, u_lobe, {ux, uy});
          if (a.wi != b.wi || a.value != b.value || a.pdf != b.pdf || a.flags != b.flags) return true;
        }
      }
  return false;
}

}  // namespace

TEST(LobeChoice, EveryModelThatReadsTheLobeNumberSaysSo) {
  auto cases = test::non_delta_cases();
  cases.push_back({"mirror", Mirror{Rgb(0.9f)}});
  cases.push_back({"glass", Dielectric{1.5f}});
  int readers = 0;
  for (const auto& c : cases) {
    const bool reads = reads_lobe_number(c.bsdf);
    readers += reads;
    if (reads) {
      EXPECT_TRUE(picks_lobe(c.bsdf)) << c.name << " reads u_lobe but its kPicksLobe is false";
    }
  }
  // Mixed Phong and Blinn, rough plastic and glass choose lobes: the check above has cases to fail on.
  EXPECT_GE(readers, 4);
}
