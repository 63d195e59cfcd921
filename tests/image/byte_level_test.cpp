// Finest texture levels held as 8-bit codes (image/byte_level.h): exact, or not at all.

#include "radiant/image/byte_level.h"

#include <gtest/gtest.h>

#include <cstring>

#include "image/scratch_dir.h"
#include "radiant/image/image_io.h"
#include "radiant/image/mipmap.h"
#include "radiant/image/texture_image.h"

namespace radiant {
namespace {

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A width x height image of 8-bit codes decoded as the texture reader decodes them.
Film coded(int width, int height, bool raw) {
  Film f(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      f.at(x, y) = {decoded_8bit((x * 37 + y * 11) % 256, raw), decoded_8bit((x * 5 + y * 91) % 256, raw),
                    decoded_8bit((x + y) % 256, raw)};
  return f;
}

TEST(ByteLevel, KeepsEveryTexelOfAnEightBitImageBitForBit) {
  for (const bool raw : {true, false}) {
    const Film f = coded(67, 41, raw);
    const auto bytes = ByteLevel::exactly(f);
    ASSERT_TRUE(bytes.has_value()) << "raw " << raw;
    ASSERT_EQ(bytes->width(), 67);
    ASSERT_EQ(bytes->height(), 41);
    for (int y = 0; y < 41; ++y)
      for (int x = 0; x < 67; ++x) {
        const Rgb a = f.at(x, y), b = bytes->at(x, y);
        ASSERT_TRUE(same_bits(a.r, b.r) && same_bits(a.g, b.g) && same_bits(a.b, b.b)) << x << ", " << y;
      }
  }
}

TEST(ByteLevel, RefusesAnImageWithOneValueNoCodeGives) {
  Film f = coded(16, 16, false);
  f.at(9, 3).g = std::nextafter(f.at(9, 3).g, 1.0f);
  EXPECT_FALSE(ByteLevel::exactly(f).has_value());
  Film hdr = coded(16, 16, true);
  hdr.at(0, 0).r = 1.5f;
  EXPECT_FALSE(ByteLevel::exactly(hdr).has_value());
}

// The pyramid's lookups are the same, bit for bit, whether its finest level is held as codes
// or as floats: the same image with one far texel nudged off its code is kept as floats.
TEST(ByteLevel, MipMapLookupsAreTheSameAsWithFloatTexels) {
  const Film f = coded(64, 64, false);
  Film nudged = f;
  nudged.at(63, 63).r = std::nextafter(f.at(63, 63).r, 1.0f);
  const MipMap bytes(f), floats(nudged);
  ASSERT_TRUE(bytes.finest_level_in_bytes());
  ASSERT_FALSE(floats.finest_level_in_bytes());
  for (int i = 0; i < 400; ++i) {
    const Vec2 st{float(i % 20) / 25 + 0.013f, float(i / 20) / 25 + 0.007f};  // away from texel (63, 63)
    for (const TextureWrap wrap : {TextureWrap::kRepeat, TextureWrap::kClamp}) {
      const Rgb a = bytes.bilinear(0, st, wrap), b = floats.bilinear(0, st, wrap);
      ASSERT_TRUE(same_bits(a.r, b.r) && same_bits(a.g, b.g) && same_bits(a.b, b.b)) << st.x << ", " << st.y;
      const Rgb c = bytes.nearest(0, st, wrap), d = floats.nearest(0, st, wrap);
      ASSERT_TRUE(same_bits(c.g, d.g));
    }
  }
}

// What an 8-bit PNG gives, read as colour or raw, is held as codes.
TEST(ByteLevel, EightBitPngTexturesAreHeldAsCodes) {
  const test::ScratchDir dir;
  const std::string path = dir.file("codes.png");
  write_image(coded(32, 16, false), path);
  EXPECT_TRUE(MipMap(read_texture_image(path, false)).finest_level_in_bytes());
  EXPECT_TRUE(MipMap(read_texture_image(path, true)).finest_level_in_bytes());
}

}  // namespace
}  // namespace radiant
