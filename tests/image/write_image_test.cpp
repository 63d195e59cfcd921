#include "radiant/image/image_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

#include "radiant/color/srgb.h"
#include "scratch_dir.h"
#include "support/faulty_file_ops.h"
#include "test_films.h"

using namespace radiant;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <typename Exception>
void expect_throw_naming(const std::string& path, const Film& film) {
  try {
    write_image(film, path);
    FAIL() << "expected an exception for " << path;
  } catch (const Exception& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(WriteImage, ExposureScalesByTwoPerStop) {
  test::ScratchDir dir;
  const Film film = test::asymmetric_film();
  write_image(film, dir.file("plus2.pfm"), {.exposure_stops = 2});
  write_image(film, dir.file("minus1.pfm"), {.exposure_stops = -1});
  const Film plus2 = read_image(dir.file("plus2.pfm")), minus1 = read_image(dir.file("minus1.pfm"));
  for (std::size_t i = 0; i < film.pixels().size(); ++i) {
    EXPECT_EQ(plus2.pixels()[i], film.pixels()[i] * 4.0f);
    EXPECT_EQ(minus1.pixels()[i], film.pixels()[i] * 0.5f);
  }
}

TEST(WriteImage, ExposureAppliesBeforePngClamping) {
  test::ScratchDir dir;
  // 0.125 lifted by two stops is 0.5, which encodes to 188 and decodes close to 0.5 again;
  // 0.5 lifted by two stops is 2, which clamps to white.
  Film film(2, 1);
  film.at(0, 0) = Rgb(0.125f);
  film.at(1, 0) = Rgb(0.5f);
  write_image(film, dir.file("e.png"), {.exposure_stops = 2});
  const Film back = read_image(dir.file("e.png"));
  EXPECT_NEAR(back.at(0, 0).g, srgb_decode(188.0f / 255.0f), 1e-6f);
  EXPECT_EQ(back.at(1, 0), Rgb(1.0f));
}

TEST(WriteImage, NonFinitePixelsAreZeroedAndCounted) {
  test::ScratchDir dir;
  Film film = test::constant_film(3, 2, Rgb(0.5f));
  film.at(0, 0) = {kNaN, 0.25f, 0.5f};
  film.at(1, 0) = {kInf, -kInf, kNaN};
  film.at(2, 1) = {0.75f, 0.5f, -kInf};
  for (const char* name : {"s.pfm", "s.exr", "s.png"}) {
    const WriteReport report = write_image(film, dir.file(name));
    EXPECT_EQ(report.nonfinite_pixels, 3u) << name;
    const Film back = read_image(dir.file(name));
    for (const Rgb& p : back.pixels()) EXPECT_TRUE(p.is_finite()) << name;
    EXPECT_EQ(back.at(0, 0).r, 0.0f) << name;
    EXPECT_NEAR(back.at(0, 0).g, 0.25f, 0.004f) << name;  // finite channels survive, to PNG precision
    EXPECT_EQ(back.at(1, 0), Rgb(0.0f)) << name;
    EXPECT_EQ(back.at(2, 1).b, 0.0f) << name;
  }
}

TEST(WriteImage, OverflowFromExposureCountsAsNonFinite) {
  test::ScratchDir dir;
  const WriteReport report = write_image(test::constant_film(2, 1, Rgb(3e38f)), dir.file("o.pfm"),
                                         {.exposure_stops = 4});
  EXPECT_EQ(report.nonfinite_pixels, 2u);
  EXPECT_EQ(read_image(dir.file("o.pfm")).at(1, 0), Rgb(0.0f));
}

TEST(WriteImage, CleanFilmReportsNoNonFinitePixels) {
  test::ScratchDir dir;
  EXPECT_EQ(write_image(test::asymmetric_film(), dir.file("c.exr")).nonfinite_pixels, 0u);
}

TEST(WriteImage, PngClampsNegativeValuesToBlack) {
  test::ScratchDir dir;
  write_image(test::constant_film(1, 1, {-0.5f, 0.5f, -1e-9f}), dir.file("n.png"));
  const Rgb back = read_image(dir.file("n.png")).at(0, 0);
  EXPECT_EQ(back.r, 0.0f);
  EXPECT_EQ(back.b, 0.0f);
  EXPECT_GT(back.g, 0.49f);
}

TEST(WriteImage, ExtensionIsCaseInsensitive) {
  test::ScratchDir dir;
  write_image(test::asymmetric_film(), dir.file("UPPER.PFM"));
  EXPECT_EQ(read_image(dir.file("UPPER.PFM")).pixels(), test::asymmetric_film().pixels());
}

TEST(WriteImage, UnknownExtensionThrowsInvalidArgumentAndWritesNothing) {
  test::ScratchDir dir;
  expect_throw_naming<std::invalid_argument>(dir.file("picture.jpg"), test::asymmetric_film());
  expect_throw_naming<std::invalid_argument>(dir.file("no_extension"), test::asymmetric_film());
  EXPECT_THROW(read_image(dir.file("picture.tga")), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(WriteImage, EmptyFilmThrowsInvalidArgument) {
  test::ScratchDir dir;
  expect_throw_naming<std::invalid_argument>(dir.file("empty.png"), Film());
  EXPECT_TRUE(dir.entries().empty());
}

TEST(WriteImage, MissingDirectoryThrowsAndLeavesNothing) {
  test::ScratchDir dir;
  for (const char* name : {"nowhere/a.png", "nowhere/a.exr", "nowhere/a.pfm"})
    expect_throw_naming<std::runtime_error>(dir.file(name), test::asymmetric_film());
  EXPECT_TRUE(dir.entries().empty());
}

TEST(WriteImage, FailedRenameLeavesTheTargetIntactAndNoTemporary) {
  test::ScratchDir dir;
  // A directory at the target path makes the final rename fail after the temporary was written.
  const std::string target = dir.file("occupied.exr");
  std::filesystem::create_directory(target);
  { std::ofstream(dir.file("occupied.exr/keep.txt")) << "precious"; }
  expect_throw_naming<std::runtime_error>(target, test::asymmetric_film());
  EXPECT_TRUE(std::filesystem::is_directory(target));
  EXPECT_EQ(file_text(dir.file("occupied.exr/keep.txt")), "precious");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"occupied.exr"});
}

TEST(WriteImage, SuccessfulWriteReplacesAnExistingFileAndLeavesNoTemporary) {
  test::ScratchDir dir;
  const std::string target = dir.file("r.pfm");
  { std::ofstream(target) << "old contents"; }
  write_image(test::asymmetric_film(), target);
  EXPECT_EQ(read_image(target).pixels(), test::asymmetric_film().pixels());
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"r.pfm"});
}

// Every format goes through the checked writer: a disk that fills up part-way through the file
// is an error naming it, and the previous image is still there, whole (it used to be cut short
// or emptied, with success reported).
TEST(WriteImage, AFullDiskIsAnErrorAndKeepsThePreviousImageInEveryFormat) {
  const Film film = test::constant_film(64, 48, Rgb(0.25f, 0.5f, 0.75f));
  for (const char* name : {"a.png", "a.exr", "a.pfm"}) {
    test::ScratchDir dir;
    const std::string path = dir.file(name);
    write_image(film, path);
    const auto before = std::filesystem::file_size(path);
    ASSERT_GT(before, 100u) << name;
    test::FaultyFileOps full;
    full.capacity = 50;  // the device fills 50 bytes into the new file
    try {
      write_image(Film(64, 48), path, {.file_ops = &full});
      ADD_FAILURE() << name << ": a full disk was reported as success";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_EQ(std::filesystem::file_size(path), before) << name;
    EXPECT_EQ(read_image(path).width(), 64) << name;  // still a complete, readable image
    EXPECT_EQ(dir.entries(), std::vector<std::string>{name}) << name;
  }
}
