#include "radiant/image/pfm_io.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "radiant/image/image_io.h"
#include "scratch_dir.h"
#include "test_films.h"

using namespace radiant;

namespace {

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

float little_endian_float_at(const std::string& bytes, std::size_t offset) {
  unsigned char b[4];
  std::memcpy(b, bytes.data() + offset, 4);
  const std::uint32_t bits = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
                             std::uint32_t(b[3]) << 24;
  return std::bit_cast<float>(bits);
}

std::string big_endian_bytes(float v) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(v);
  return {char(bits >> 24), char(bits >> 16), char(bits >> 8), char(bits)};
}

void expect_read_fails_naming(const std::string& path) {
  try {
    read_image(path);
    FAIL() << "expected std::runtime_error for " << path;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Pfm, RoundTripIsExact) {
  test::ScratchDir dir;
  Film original = test::asymmetric_film(5, 3);
  original.at(2, 1) = {-3.5f, 1e30f, 1e-30f};
  write_image(original, dir.file("a.pfm"));
  const Film back = read_image(dir.file("a.pfm"));
  ASSERT_EQ(back.width(), 5);
  ASSERT_EQ(back.height(), 3);
  EXPECT_EQ(back.pixels(), original.pixels());
}

TEST(Pfm, RoundTripKeepsTopLeftPixelAndOrientation) {
  test::ScratchDir dir;
  Film film(2, 3);
  film.at(0, 0) = {1, 0, 0};  // top-left is red, bottom-right is blue: any flip moves them
  film.at(1, 2) = {0, 0, 1};
  write_image(film, dir.file("o.pfm"));
  const Film back = read_image(dir.file("o.pfm"));
  EXPECT_EQ(back.at(0, 0), Rgb(1, 0, 0));
  EXPECT_EQ(back.at(1, 2), Rgb(0, 0, 1));
  EXPECT_EQ(back.at(1, 0), Rgb(0, 0, 0));
  EXPECT_EQ(back.at(0, 2), Rgb(0, 0, 0));
}

TEST(Pfm, FileIsLittleEndianWithRowsBottomToTop) {
  test::ScratchDir dir;
  const Film film = test::asymmetric_film(3, 2);
  write_image(film, dir.file("f.pfm"));
  const std::string bytes = file_bytes(dir.file("f.pfm"));
  const std::string header = "PF\n3 2\n-1\n";
  ASSERT_EQ(bytes.size(), header.size() + 3 * 2 * 3 * sizeof(float));
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  // The first stored pixel is the bottom-left one; the top-left comes after one full row.
  EXPECT_EQ(little_endian_float_at(bytes, header.size()), film.at(0, 1).r);
  EXPECT_EQ(little_endian_float_at(bytes, header.size() + 4), film.at(0, 1).g);
  EXPECT_EQ(little_endian_float_at(bytes, header.size() + 3 * 3 * 4), film.at(0, 0).r);
}

TEST(Pfm, ReadsBigEndianGreyFiles) {
  test::ScratchDir dir;
  {
    std::ofstream out(dir.file("g.pfm"), std::ios::binary);
    out << "Pf\n2 2\n1.0\n";  // positive scale means big-endian
    for (float v : {0.25f, 0.5f, 1.0f, 2.0f}) out << big_endian_bytes(v);
  }
  const Film back = read_image(dir.file("g.pfm"));
  ASSERT_EQ(back.width(), 2);
  ASSERT_EQ(back.height(), 2);
  EXPECT_EQ(back.at(0, 1), Rgb(0.25f));  // first stored row is the bottom one
  EXPECT_EQ(back.at(1, 1), Rgb(0.5f));
  EXPECT_EQ(back.at(0, 0), Rgb(1.0f));
  EXPECT_EQ(back.at(1, 0), Rgb(2.0f));
}

TEST(Pfm, TruncatedFileThrowsNamingIt) {
  test::ScratchDir dir;
  { std::ofstream(dir.file("short.pfm"), std::ios::binary) << "PF\n100 100\n-1\n" << std::string(64, '\0'); }
  expect_read_fails_naming(dir.file("short.pfm"));
}

TEST(Pfm, MalformedHeaderAndMissingFileThrowNamingThem) {
  test::ScratchDir dir;
  { std::ofstream(dir.file("magic.pfm")) << "P6\n1 1\n255\n"; }
  { std::ofstream(dir.file("size.pfm")) << "PF\n-1 4\n-1\n"; }
  expect_read_fails_naming(dir.file("magic.pfm"));
  expect_read_fails_naming(dir.file("size.pfm"));
  expect_read_fails_naming(dir.file("missing.pfm"));
}

// Reads `path` with the address space limited to 1 GiB and exits 0 if the read is refused
// with a message naming the file (2 if without the name, 3 on any other exception, 4 if read).
[[noreturn]] void read_pfm_within_1_gib(const std::string& path) {
  const rlim_t gib = rlim_t(1) << 30;
  const rlimit limit{gib, gib};
  setrlimit(RLIMIT_AS, &limit);
  try {
    read_pfm(path);
  } catch (const std::runtime_error& e) {
    std::_Exit(std::string(e.what()).find(std::filesystem::path(path).filename().string()) != std::string::npos ? 0 : 2);
  } catch (...) {
    std::_Exit(3);
  }
  std::_Exit(4);
}

// The header comes from the first 256 bytes only (issue 14): read as stream tokens, a 2 GiB
// sparse file of zeros after "PF" was held whole as the magic word.
TEST(Pfm, AHugeFileOfOneWordIsRefusedFromItsFirstBytes) {
  test::ScratchDir dir;
  const std::string word = dir.file("word.pfm");
  { std::ofstream(word, std::ios::binary) << "PF"; }
  std::filesystem::resize_file(word, std::uintmax_t(2) << 30);
  // In a child limited to 1 GiB of address space: holding the word would fail with bad_alloc.
  EXPECT_EXIT(read_pfm_within_1_gib(word), ::testing::ExitedWithCode(0), "");
  const std::string spaces = dir.file("spaces.pfm");
  { std::ofstream(spaces, std::ios::binary) << "PF" << std::string(300, ' ') << "2 2\n-1\n" << std::string(48, '\0'); }
  EXPECT_THROW(read_pfm(spaces), std::runtime_error);  // the size lies beyond the header's bytes
  // A header with ordinary spacing still reads.
  const std::string good = dir.file("good.pfm");
  { std::ofstream(good, std::ios::binary) << "PF\n2  1\n-1.0\n" << std::string(24, '\0'); }
  EXPECT_EQ(read_pfm(good).width(), 2);
}
