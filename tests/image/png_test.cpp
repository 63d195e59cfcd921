#include "radiant/image/png_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "radiant/color/srgb.h"
#include "radiant/image/image_io.h"
#include "scratch_dir.h"
#include "test_films.h"

using namespace radiant;

namespace {
// Half of the widest sRGB 8-bit step in linear terms (the step between 254 and 255).
const float kQuantization = (srgb_decode(1.0f) - srgb_decode(254.0f / 255.0f)) / 2;
}  // namespace

TEST(Png, EncodesKnownSrgbBytes) {
  Film film(5, 1);
  film.at(0, 0) = Rgb(0.5f);
  film.at(1, 0) = Rgb(0.0f);
  film.at(2, 0) = Rgb(1.0f);
  film.at(3, 0) = Rgb(-1.0f, 3.0f, 0.0031308f);  // clamped below, clamped above, end of linear toe
  film.at(4, 0) = Rgb(0.18f);                    // photographic mid grey
  const std::vector<std::uint8_t> bytes = encode_srgb8(film);
  ASSERT_EQ(bytes.size(), 15u);
  EXPECT_EQ(bytes[0], 188);
  EXPECT_EQ(bytes[3], 0);
  EXPECT_EQ(bytes[6], 255);
  EXPECT_EQ(bytes[9], 0);
  EXPECT_EQ(bytes[10], 255);
  EXPECT_EQ(bytes[11], 10);  // 0.0031308 * 12.92 * 255 = 10.3
  EXPECT_EQ(bytes[12], 118);
}

TEST(Png, RoundTripIsWithinEightBitQuantization) {
  test::ScratchDir dir;
  const Film original = test::asymmetric_film(4, 3);
  write_image(original, dir.file("a.png"));
  const Film back = read_image(dir.file("a.png"));
  ASSERT_EQ(back.width(), 4);
  ASSERT_EQ(back.height(), 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(back.at(x, y)[c], original.at(x, y)[c], kQuantization);
}

TEST(Png, HalfGreyDecodesFromByte188) {
  test::ScratchDir dir;
  write_image(test::constant_film(1, 1, Rgb(0.5f)), dir.file("g.png"));
  const Rgb back = read_image(dir.file("g.png")).at(0, 0);
  EXPECT_NEAR(back.r, srgb_decode(188.0f / 255.0f), 1e-6);
  // 0.5 encodes to 187.5 and rounds up, so it comes back almost half an 8-bit step high.
  EXPECT_NEAR(back.r, 0.5f, srgb_decode(189.0f / 255.0f) - srgb_decode(188.0f / 255.0f));
  EXPECT_EQ(back.r, back.g);
  EXPECT_EQ(back.g, back.b);
}

TEST(Png, RewritingADecodedImageReproducesTheSameBytes) {
  test::ScratchDir dir;
  const Film original = test::asymmetric_film(4, 3);
  write_image(original, dir.file("a.png"));
  const Film back = read_image(dir.file("a.png"));
  EXPECT_EQ(encode_srgb8(back), encode_srgb8(original));
}

TEST(Png, ReadingGarbageThrowsNamingTheFile) {
  test::ScratchDir dir;
  { std::ofstream(dir.file("bad.png")) << "this is not a png"; }
  try {
    read_image(dir.file("bad.png"));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.png"), std::string::npos) << e.what();
  }
}
