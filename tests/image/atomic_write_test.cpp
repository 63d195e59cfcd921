#include "radiant/image/atomic_write.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "scratch_dir.h"

using namespace radiant;

namespace {
std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST(AtomicWrite, WriterFailingHalfwayLeavesTheOldFileAndNoTemporary) {
  test::ScratchDir dir;
  const std::string target = dir.file("image.png");
  { std::ofstream(target) << "the previous good image"; }
  std::string temporary_seen;
  try {
    write_atomically(target, [&](const std::string& temporary) {
      temporary_seen = temporary;
      std::ofstream(temporary) << "half an ima";
      throw std::runtime_error("disk full");
    });
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(target), std::string::npos) << message;
    EXPECT_NE(message.find("disk full"), std::string::npos) << message;
  }
  EXPECT_EQ(file_text(target), "the previous good image");
  EXPECT_FALSE(temporary_seen.empty());
  EXPECT_FALSE(std::filesystem::exists(temporary_seen));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"image.png"});
}

TEST(AtomicWrite, TemporaryLivesBesideTheTargetAndBecomesIt) {
  test::ScratchDir dir;
  const std::string target = dir.file("out.exr");
  std::string temporary_seen;
  write_atomically(target, [&](const std::string& temporary) {
    temporary_seen = temporary;
    std::ofstream(temporary) << "new";
  });
  EXPECT_EQ(std::filesystem::path(temporary_seen).parent_path(), dir.path());
  EXPECT_NE(temporary_seen, target);
  EXPECT_EQ(file_text(target), "new");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.exr"});
}

TEST(AtomicWrite, EachWriteUsesItsOwnTemporary) {
  test::ScratchDir dir;
  std::string first, second;
  write_atomically(dir.file("a"), [&](const std::string& t) { first = t; std::ofstream(t) << 1; });
  write_atomically(dir.file("a"), [&](const std::string& t) { second = t; std::ofstream(t) << 2; });
  EXPECT_NE(first, second);
  EXPECT_EQ(file_text(dir.file("a")), "2");
}
