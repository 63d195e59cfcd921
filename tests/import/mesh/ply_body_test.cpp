// The PLY body check (ply_header.h): list lengths are weighed against the bytes that remain
// before assimp allocates for them (issue 14: a 220-byte file whose face claims 2^31 corners
// grew past 6 GB).

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "radiant/import/mesh/mesh_file.h"
#include "radiant/scene/scene_error.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

std::string header(const std::string& format, const std::string& count_type) {
  return "ply\nformat " + format + " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list " + count_type + " int vertex_indices\nend_header\n";
}

template <class T>
std::string bytes_of(T value, bool big_endian = false) {
  std::string s(sizeof value, '\0');
  std::memcpy(s.data(), &value, sizeof value);
  if (big_endian) s = std::string(s.rbegin(), s.rend());
  return s;
}

std::string vertices(bool big_endian = false) {
  std::string s;
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) s += bytes_of(v, big_endian);
  return s;
}

std::string indices(bool big_endian = false) {
  return bytes_of(std::int32_t{0}, big_endian) + bytes_of(std::int32_t{1}, big_endian) + bytes_of(std::int32_t{2}, big_endian);
}

// The message loading the file throws, or "" if it loads.
std::string load_error(const std::string& text) {
  const test::TempDir dir;
  const std::string path = dir.write("t.ply", text);
  try {
    load_mesh_file(path);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string memory_load_error(const std::string& text) {
  const MemoryFile file{"t.ply", text};
  try {
    load_mesh_memory({&file, 1});
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(PlyBody, AWellFormedFileLoadsInEveryEncoding) {
  EXPECT_EQ(load_error(header("binary_little_endian", "uint") + vertices() + bytes_of(std::uint32_t{3}) + indices()), "");
  EXPECT_EQ(load_error(header("binary_big_endian", "uchar") + vertices(true) + std::string(1, '\3') + indices(true)), "");
  EXPECT_EQ(load_error(header("ascii", "uchar") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2"), "");
}

TEST(PlyBody, AListLongerThanTheFileIsRefusedBeforeAssimpAllocatesIt) {
  const std::string binary = header("binary_little_endian", "uint") + vertices() + bytes_of(std::uint32_t{1u << 31}) + indices();
  EXPECT_LT(binary.size(), 250u);
  for (const std::string& message : {load_error(binary), memory_load_error(binary)})
    EXPECT_NE(message.find("t.ply: element 'face' 0: a list of 2147483648 entries needs more data than the file holds"),
              std::string::npos)
        << message;
  const std::string big_endian = header("binary_big_endian", "uint") + vertices(true) + bytes_of(std::uint32_t{1u << 31}, true) + indices(true);
  EXPECT_NE(load_error(big_endian).find("a list of 2147483648 entries"), std::string::npos);
  const std::string ascii = header("ascii", "uint") + "0 0 0\n1 0 0\n0 1 0\n2147483648 0 1 2\n";
  EXPECT_NE(load_error(ascii).find("element 'face' 0: a list of 2147483648 entries"), std::string::npos) << load_error(ascii);
  // One entry more than the three that are there.
  EXPECT_NE(load_error(header("binary_little_endian", "uint") + vertices() + bytes_of(std::uint32_t{4}) + indices())
                .find("a list of 4 entries"),
            std::string::npos);
}

TEST(PlyBody, NegativeAndNonIntegerLengthsAndTruncatedBodiesAreRefused) {
  EXPECT_NE(load_error(header("binary_little_endian", "int") + vertices() + bytes_of(std::int32_t{-3}) + indices())
                .find("element 'face' 0: a list has a negative length"),
            std::string::npos);
  EXPECT_NE(load_error(header("ascii", "uchar") + "0 0 0\n1 0 0\n0 1 0\n3.5 0 1 2\n").find("list length '3.5' is not a count"),
            std::string::npos);
  EXPECT_NE(load_error(header("ascii", "uchar") + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n").find("the file ends inside it"),
            std::string::npos);
  EXPECT_NE(load_error(header("ascii", "float") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").find("a list's length must have an integer type"),
            std::string::npos);
}

// An element of no properties takes no bytes, so a count of 10^12 fitted any file, and
// assimp's ASCII reader counted through them for ever.
TEST(PlyBody, AnElementWithoutPropertiesButWithInstancesIsRefused) {
  const std::string empty = "ply\nformat ascii 1.0\nelement empty 1000000000000\nelement vertex 3\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                            "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_NE(load_error(empty).find("element 'empty' has 1000000000000 instances but no properties"), std::string::npos)
      << load_error(empty);
}

}  // namespace
}  // namespace radiant
