// Textures (material/texture.h, image/texture_image.h): the checkerboard and its exact box
// filter, image decoding, and refusals.

#include "radiant/material/texture.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "radiant/color/srgb.h"
#include "radiant/image/image_io.h"
#include "radiant/image/texture_image.h"
#include "radiant/material/textured_bsdf.h"
#include "radiant/math/rng.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

const CheckerTexture kChecks{Rgb(1, 0, 0), Rgb(0, 0, 1), {}};

TEST(Checkerboard, SquaresOfHalfAUnitStartingWithColor0) {
  EXPECT_EQ(eval_texture(kChecks, {0.1f, 0.1f}), Rgb(1, 0, 0));
  EXPECT_EQ(eval_texture(kChecks, {0.6f, 0.1f}), Rgb(0, 0, 1));
  EXPECT_EQ(eval_texture(kChecks, {0.6f, 0.7f}), Rgb(1, 0, 0));
  EXPECT_EQ(eval_texture(kChecks, {-0.1f, 0.1f}), Rgb(0, 0, 1));
  EXPECT_EQ(texture_mean(kChecks), Rgb(0.5f, 0, 0.5f));
}

// The box filter is exact: the mean over a square footprint equals a fine numerical average.
TEST(Checkerboard, TheBoxFilterIsTheExactMeanOverTheFootprint) {
  Rng rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    const Vec2 c{rng.next_float() * 4 - 2, rng.next_float() * 4 - 2};
    const float w = 0.05f + rng.next_float() * 1.5f;
    double sum = 0;
    constexpr int n = 400;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        sum += eval_texture(kChecks, {c.x + w * ((float(i) + 0.5f) / n - 0.5f), c.y + w * ((float(j) + 0.5f) / n - 0.5f)}).r;
    EXPECT_NEAR(eval_texture(kChecks, c, UvFootprint::isotropic(w)).r, sum / (n * n), 4e-3) << c.x << ", " << c.y << " width " << w;
  }
  // A footprint of whole periods sees the mean exactly.
  EXPECT_NEAR(eval_texture(kChecks, {0.3f, 0.8f}, UvFootprint::isotropic(3)).r, 0.5f, 1e-6f);
}

TEST(TexturedBsdf, TheTextureSetsTheMainColourOfEveryModelThatHasOne) {
  Bsdf lambert = Lambert{};
  set_reflectance(lambert, Rgb(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(std::get<Lambert>(lambert).reflectance, Rgb(0.1f, 0.2f, 0.3f));
  Bsdf phong = Phong{};
  set_reflectance(phong, Rgb(0.25f));
  EXPECT_EQ(std::get<Phong>(phong).kd, Rgb(0.25f));
  EXPECT_TRUE(has_reflectance(Plastic{}));
  EXPECT_FALSE(has_reflectance(Conductor{}));
  EXPECT_FALSE(has_reflectance(Dielectric{}));
}

// A channel texture gives one channel of its source in all three, at every point and in its
// mean, and costs its source's lookups.
TEST(ChannelTexture, PicksOneChannelOfItsSource) {
  const auto checks = texture_node(CheckerTexture{Rgb(0.1f, 0.2f, 0.3f), Rgb(0.7f, 0.8f, 0.9f), {}});
  const ChannelTexture green{checks, 1}, blue{checks, 2};
  EXPECT_EQ(eval_texture(green, {0.1f, 0.1f}), Rgb(0.2f));
  EXPECT_EQ(eval_texture(green, {0.6f, 0.1f}), Rgb(0.8f));
  EXPECT_EQ(eval_texture(blue, {0.6f, 0.1f}), Rgb(0.9f));
  EXPECT_EQ(eval_texture(ChannelTexture{checks, 0}, {0.1f, 0.1f}), Rgb(0.1f));
  EXPECT_NEAR(texture_mean(green).r, 0.5f, 1e-6f);
  EXPECT_NEAR(texture_mean(blue).b, 0.6f, 1e-6f);
  EXPECT_EQ(texture_lookups(green, kMaxTextureLookups), 1u);
  EXPECT_EQ(texture_lookups(ChannelTexture{texture_node(ScaleTexture{checks, checks}), 1}, kMaxTextureLookups), 2u);
}

// A roughness texture's value becomes the GGX alpha as the material says: as it is, its
// square root (pbrt's remapping) or its square (glTF's perceptual roughness).
TEST(TexturedBsdf, TheRoughnessMapTurnsTheTextureIntoTheAlpha) {
  const std::vector<Texture> textures{ConstantTexture{Rgb(0.25f)}};
  Material m{"rough", Glossy{}, true};
  m.maps.roughness = 0;
  const auto alpha = [&](RoughnessMap map) {
    m.maps.roughness_map = map;
    return std::get<Glossy>(bsdf_at(m, textures, {0.5f, 0.5f}, {})).roughness;
  };
  EXPECT_FLOAT_EQ(alpha(RoughnessMap::kAlpha), 0.25f);
  EXPECT_FLOAT_EQ(alpha(RoughnessMap::kSqrt), 0.5f);
  EXPECT_FLOAT_EQ(alpha(RoughnessMap::kSquare), 0.0625f);
}

// An 8-bit image is decoded from sRGB: mid-grey 128 is 0.2158605 linear; raw, it is 128/255.
TEST(TextureImage, EightBitValuesAreDecodedFromSrgbUnlessRaw) {
  const test::TempDir dir;
  const std::string path = (std::filesystem::path(dir.path()) / "grey.png").string();
  Film grey(2, 2);
  for (Rgb& p : grey.pixels()) p = Rgb(srgb_decode(128.0f / 255));
  write_image(grey, path);
  EXPECT_NEAR(read_texture_image(path, false).at(1, 1).g, 0.2158605f, 1e-6f);
  EXPECT_NEAR(read_texture_image(path, true).at(1, 1).g, 128.0f / 255, 1e-6f);
}

// The first bytes of a PNG whose header claims side x side pixels, and nothing after them.
std::string png_header(std::uint32_t side) {
  auto be32 = [](std::uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  const std::string ihdr_body = "IHDR" + be32(side) + be32(side) + std::string{8, 2, 0, 0, 0};
  const auto crc = crc32(0, reinterpret_cast<const Bytef*>(ihdr_body.data()), uInt(ihdr_body.size()));
  return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr_body + be32(std::uint32_t(crc));
}

// A PNG whose header claims more pixels than a texture may have is refused from the header
// alone; stb_image refuses 100000 x 100000 itself (more than 1 GiB to decode).
TEST(TextureImage, AHugeImageHeaderIsRefusedBeforeAnyAllocation) {
  const test::TempDir dir;
  const std::string path = dir.write("huge.png", png_header(17000));
  try {
    read_texture_image(path, false);
    FAIL() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("17000 x 17000 pixels is more than a texture may have"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_texture_image(dir.write("huger.png", png_header(100000)), false), std::runtime_error);
  EXPECT_THROW(read_texture_image(dir.write("text.png", "not an image at all"), false), std::runtime_error);
}

// Texels that are not finite or are negative (EXR, PFM and HDR can hold them) are refused,
// naming the pixel: they would spread through every filtered lookup.
TEST(TextureImage, NonFiniteOrNegativeTexelsAreRefused) {
  const test::TempDir dir;
  const float values[3] = {0.5f, std::numeric_limits<float>::quiet_NaN(), 0.5f};
  std::string pfm = "PF\n1 1\n-1\n";
  pfm.append(reinterpret_cast<const char*>(values), sizeof values);
  try {
    read_texture_image(dir.write("nan.pfm", pfm), true);
    FAIL() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("pixel (0, 0) is not a finite, non-negative value"), std::string::npos) << e.what();
  }
}

// A scale with a constant folds into the other texture: the same values, one lookup.
TEST(ScaleTexture, AConstantFoldsIntoAnImageCheckerOrConstant) {
  Film ramp(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) ramp.at(x, y) = Rgb(float(x) / 8, float(y) / 8, 0.5f);
  ImageTexture image;
  image.image = std::make_shared<const MipMap>(ramp);
  const Rgb c{0.5f, 2, 0.25f};
  const Texture folded = scale_texture(texture_node(image), texture_node(ConstantTexture{c}));
  ASSERT_TRUE(std::holds_alternative<ImageTexture>(folded));
  EXPECT_EQ(texture_lookups(folded, 64), 1u);
  for (const Vec2 uv : {Vec2{0.1f, 0.2f}, Vec2{0.7f, 0.4f}}) {
    const Rgb expect = eval_texture(image, uv) * c, got = eval_texture(folded, uv);
    EXPECT_FLOAT_EQ(got.r, expect.r);
    EXPECT_FLOAT_EQ(got.g, expect.g);
    EXPECT_FLOAT_EQ(got.b, expect.b);
  }
  const Texture checker = scale_texture(texture_node(ConstantTexture{c}), texture_node(CheckerTexture{}));
  ASSERT_TRUE(std::holds_alternative<CheckerTexture>(checker));
  EXPECT_FLOAT_EQ(eval_texture(checker, {0.1f, 0.1f}).g, 2 * eval_texture(CheckerTexture{}, {0.1f, 0.1f}).g);
  const Texture two = scale_texture(texture_node(ConstantTexture{c}), texture_node(ConstantTexture{Rgb(3)}));
  EXPECT_FLOAT_EQ(eval_texture(two, {}).b, 0.75f);
  // Two images stay a product of two lookups.
  EXPECT_TRUE(std::holds_alternative<ScaleTexture>(scale_texture(texture_node(image), texture_node(image))));
}

}  // namespace
}  // namespace radiant
