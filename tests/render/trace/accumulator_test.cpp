// Checkpoints (Accumulator::save/load): they resume exactly, carry a checksum so that damage
// is refused instead of resumed (a flipped byte once resumed as a pixel of 6.6e35), and a
// checkpoint that cannot be written does not cost the render.

#include "radiant/render/trace/accumulator.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "radiant/render/trace/trace_renderer.h"
#include "radiant/geometry/shapes.h"
#include "trace_test_scenes.h"

using namespace radiant;
using namespace radiant::trace;

namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))).string();
}

Accumulator sample_accumulator() {
  Accumulator a(5, 3);
  for (std::size_t i = 0; i < 15; ++i)
    for (std::size_t k = 0; k <= i % 4; ++k) a.add(i, Rgb(float(i), 0.5f * float(k), 1));
  return a;
}

std::string load_error(const std::string& path, std::uint64_t fingerprint = 42) {
  try {
    Accumulator::load(path, fingerprint, 5, 3);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(loaded)";
}

void flip_bit(const std::string& path, std::uintmax_t offset) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(std::streamoff(offset));
  const char c = char(f.get());
  f.seekp(std::streamoff(offset));
  f.put(char(c ^ 0x40));
}

}  // namespace

TEST(Checkpoint, ResumesExactly) {
  const Accumulator a = sample_accumulator();
  const std::string path = temp_path("radiant-ckpt");
  a.save(path, 42);
  const Accumulator b = Accumulator::load(path, 42, 5, 3);
  for (std::size_t i = 0; i < 15; ++i) {
    EXPECT_EQ(b.count(i), a.count(i));
    EXPECT_EQ(b.film().pixels()[i], a.film().pixels()[i]);
  }
  EXPECT_NE(load_error(path, 43).find("another scene"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(Checkpoint, AnyFlippedByteOrACutIsRefusedAsDamaged) {
  const Accumulator a = sample_accumulator();
  const std::string path = temp_path("radiant-ckpt-damaged");
  a.save(path, 42);
  const auto size = std::filesystem::file_size(path);
  // The fingerprint, a count, a pixel's sum and the checksum itself.
  for (const std::uintmax_t offset : {std::uintmax_t(9), std::uintmax_t(30), size - 20, size - 1}) {
    a.save(path, 42);
    flip_bit(path, offset);
    EXPECT_NE(load_error(path).find("damaged checkpoint"), std::string::npos) << "byte " << offset << ": " << load_error(path);
  }
  a.save(path, 42);
  std::filesystem::resize_file(path, size - 7);
  EXPECT_NE(load_error(path).find("cut short"), std::string::npos) << load_error(path);
  std::ofstream(path, std::ios::binary) << "RADCKPT1 an old checkpoint";
  EXPECT_NE(load_error(path).find("older Radiant"), std::string::npos) << load_error(path);
  std::ofstream(path, std::ios::binary) << "a text file";
  EXPECT_NE(load_error(path).find("not a Radiant checkpoint"), std::string::npos) << load_error(path);
  std::filesystem::remove(path);
}

// A file of the right format but made by hand, with a correct checksum over absurd sums.
TEST(Checkpoint, NegativeOrNonFiniteSumsAreRefused) {
  Accumulator a(5, 3);
  a.add(4, Rgb(-1e38f, 0, 0));
  const std::string path = temp_path("radiant-ckpt-absurd");
  a.save(path, 42);
  EXPECT_NE(load_error(path).find("not a finite, non-negative number"), std::string::npos) << load_error(path);
  std::filesystem::remove(path);
}

// Sample counts made by hand, with a correct checksum: a sum without samples, or counts near
// the 32-bit end (reported as 4.3e9 spp, and wrapping on the next sample), are refused.
TEST(Checkpoint, AbsurdSampleCountsAreRefused) {
  Accumulator a(5, 3);  // the size load_error expects
  for (std::size_t i = 0; i < 15; ++i) a.add(i, Rgb(1));
  const std::string path = temp_path("radiant-ckpt-counts");
  a.save(path, 42);
  auto with_count = [&](std::uint32_t count) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // counts (15 x 4 bytes), then sums (15 x 12 bytes), then the CRC-32 (4 bytes) end the file.
    const std::size_t counts = bytes.size() - 4 - 15 * 12 - 15 * 4;
    for (int i = 0; i < 4; ++i) bytes[counts + std::size_t(i)] = char((count >> (8 * i)) & 0xff);
    const auto crc = crc32(0, reinterpret_cast<const Bytef*>(bytes.data()), uInt(bytes.size() - 4));
    for (int i = 0; i < 4; ++i) bytes[bytes.size() - 4 + std::size_t(i)] = char((crc >> (8 * i)) & 0xff);
    const std::string edited = path + ".edited";
    std::ofstream(edited, std::ios::binary) << bytes;
    return load_error(edited);
  };
  EXPECT_EQ(with_count(1), "(loaded)");  // the edit itself keeps a good file good
  EXPECT_NE(with_count(0).find("a pixel has a sum but no samples"), std::string::npos) << with_count(0);
  EXPECT_NE(with_count(0xFFFFFFFFu).find("samples in one pixel"), std::string::npos) << with_count(0xFFFFFFFFu);
  std::filesystem::remove(path);
  std::filesystem::remove(path + ".edited");
}

TEST(Checkpoint, OneThatCannotBeWrittenIsReportedAndTheRenderKept) {
  // An emitting sphere around the camera: every pixel sees radiance 1.
  Scene s;
  const auto m = test::add_material(s, {"black", Lambert{Rgb(0)}, true});
  test::add_mesh(s, make_ico_sphere({0, 0, 0}, 10, 2), m);
  test::make_emitter(s, 0, Rgb(1), true);
  s.camera = test::camera_at({0, 0, 0}, {0, 0, -1}, 40);
  TraceOptions o;
  o.width = o.height = 8;
  o.spp = 4;
  o.threads = 1;
  o.checkpoint = temp_path("radiant-no-such-folder") + "/c.ckpt";
  TraceReport report;
  const Film film = trace::render(s, o, &report);
  EXPECT_EQ(report.samples, 8u * 8u * 4u);
  EXPECT_NE(report.checkpoint_error.find("c.ckpt"), std::string::npos) << report.checkpoint_error;
  EXPECT_NE(report.checkpoint_error.find("No such file or directory"), std::string::npos) << report.checkpoint_error;
  EXPECT_NEAR(film.pixels()[0].g, 1, 1e-5f);
}
