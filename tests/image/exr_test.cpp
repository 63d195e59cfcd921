#include "radiant/image/exr_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "radiant/image/image_io.h"
#include "scratch_dir.h"
#include "test_films.h"

using namespace radiant;

namespace {
// Values an image layer must carry: HDR, tiny, negative (difference images) and fractional.
Film hdr_film() {
  Film film = test::asymmetric_film(5, 4);
  film.at(0, 0) = {1234.5f, 1e-3f, -0.75f};
  film.at(4, 3) = {3.0e4f, 0.333333f, 7.0f};
  return film;
}
}  // namespace

TEST(Exr, FloatRoundTripIsExact) {
  test::ScratchDir dir;
  const Film original = hdr_film();
  write_image(original, dir.file("f.exr"), {.exr_half = false});
  const Film back = read_image(dir.file("f.exr"));
  ASSERT_EQ(back.width(), original.width());
  ASSERT_EQ(back.height(), original.height());
  EXPECT_EQ(back.pixels(), original.pixels());
}

TEST(Exr, HalfRoundTripIsWithinHalfPrecision) {
  test::ScratchDir dir;
  const Film original = hdr_film();
  write_image(original, dir.file("h.exr"));  // half is the default
  const Film back = read_image(dir.file("h.exr"));
  ASSERT_EQ(back.width(), original.width());
  ASSERT_EQ(back.height(), original.height());
  bool any_rounded = false;
  for (std::size_t i = 0; i < original.pixels().size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float want = original.pixels()[i][c], got = back.pixels()[i][c];
      // Half keeps 11 significant bits: relative rounding error at most 2^-11 for normal values.
      EXPECT_NEAR(got, want, std::abs(want) * 0x1p-11f + 1e-7f);
      any_rounded |= got != want;
    }
  EXPECT_TRUE(any_rounded) << "the file does not seem to hold half floats";
}

TEST(Exr, HalfFileIsSmallerThanFloatFile) {
  test::ScratchDir dir;
  Film noise(64, 64);
  unsigned state = 12345;  // incompressible content, so the size reflects the pixel type
  for (Rgb& p : noise.pixels())
    for (float* channel : {&p.r, &p.g, &p.b}) {
      state = state * 1664525u + 1013904223u;
      *channel = float(state >> 8) / 65536.0f;
    }
  write_image(noise, dir.file("h.exr"), {.exr_half = true});
  write_image(noise, dir.file("f.exr"), {.exr_half = false});
  EXPECT_LT(std::filesystem::file_size(dir.file("h.exr")), std::filesystem::file_size(dir.file("f.exr")));
}

TEST(Exr, HalfClampsValuesBeyondItsRangeInsteadOfWritingInfinity) {
  test::ScratchDir dir;
  write_image(test::constant_film(2, 2, {1e6f, -1e6f, 1.0f}), dir.file("big.exr"));
  const Rgb back = read_image(dir.file("big.exr")).at(1, 1);
  EXPECT_EQ(back.r, 65504.0f);
  EXPECT_EQ(back.g, -65504.0f);
  EXPECT_EQ(back.b, 1.0f);
}

TEST(Exr, ReadingAMissingFileThrowsNamingIt) {
  test::ScratchDir dir;
  try {
    read_image(dir.file("missing.exr"));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.exr"), std::string::npos) << e.what();
  }
}

TEST(Exr, ReadingGarbageThrowsNamingTheFile) {
  test::ScratchDir dir;
  { std::ofstream(dir.file("bad.exr")) << "not an exr file at all"; }
  try {
    read_image(dir.file("bad.exr"));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.exr"), std::string::npos) << e.what();
  }
}
