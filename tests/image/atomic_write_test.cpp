// write_file_atomically (atomic_write.h): every write, the fsync, the close and the rename are
// checked; on any failure the old file stays as it was and no temporary is left behind.

#include "radiant/image/atomic_write.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "scratch_dir.h"
#include "support/faulty_file_ops.h"
#include "support/small_disk.h"

using namespace radiant;

namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::byte> bytes_of(const std::string& s) {
  std::vector<std::byte> b(s.size());
  std::memcpy(b.data(), s.data(), s.size());
  return b;
}

// The message of the error write_file_atomically throws, or "" if it succeeds.
std::string failure_of(const std::string& path, const std::string& text, const FileOps& ops) {
  try {
    write_file_atomically(path, bytes_of(text), ops);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(AtomicWrite, TheTemporaryLivesBesideTheTargetAndBecomesIt) {
  test::ScratchDir dir;
  const std::string target = dir.file("out.exr");
  test::FaultyFileOps ops;
  write_file_atomically(target, bytes_of("new"), ops);
  ASSERT_EQ(ops.opened.size(), 1u);
  EXPECT_EQ(std::filesystem::path(ops.opened[0]).parent_path(), dir.path());
  EXPECT_NE(ops.opened[0], target);
  EXPECT_EQ(file_text(target), "new");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.exr"});
  write_file_atomically(target, bytes_of("newer"), ops);
  ASSERT_EQ(ops.opened.size(), 2u);
  EXPECT_NE(ops.opened[0], ops.opened[1]);  // each write its own temporary
  EXPECT_EQ(file_text(target), "newer");
}

TEST(AtomicWrite, ShortAndInterruptedWritesStillWriteEverything) {
  test::ScratchDir dir;
  test::FaultyFileOps ops;
  ops.most_per_write = 7;
  ops.interrupt_every = 3;
  const std::string text(1000, 'x');
  write_file_atomically(dir.file("a"), bytes_of(text), ops);
  EXPECT_EQ(file_text(dir.file("a")), text);
}

// Every way a write can fail: the old file stays, nothing else is left, and the message names
// the file and the system's reason.
TEST(AtomicWrite, EveryFailureKeepsTheOldFileAndLeavesNoTemporary) {
  struct Case {
    const char* name;
    void (*set)(test::FaultyFileOps&);
    const char* reason;
  };
  const Case cases[] = {
      {"disk full mid-file", [](test::FaultyFileOps& o) { o.capacity = 10; }, "No space left on device"},
      {"disk full at once", [](test::FaultyFileOps& o) { o.capacity = 0; }, "No space left on device"},
      {"fsync", [](test::FaultyFileOps& o) { o.fsync_error = EIO; }, "Input/output error"},
      {"close", [](test::FaultyFileOps& o) { o.close_error = EDQUOT; }, "Disk quota exceeded"},
      {"rename", [](test::FaultyFileOps& o) { o.rename_error = EXDEV; }, "Invalid cross-device link"},
  };
  for (const Case& c : cases) {
    test::ScratchDir dir;
    const std::string target = dir.file("image.png");
    { std::ofstream(target) << "the previous good image"; }
    test::FaultyFileOps ops;
    c.set(ops);
    const std::string message = failure_of(target, std::string(100, 'n'), ops);
    EXPECT_NE(message.find(target), std::string::npos) << c.name << ": " << message;
    EXPECT_NE(message.find(c.reason), std::string::npos) << c.name << ": " << message;
    EXPECT_EQ(file_text(target), "the previous good image") << c.name;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"image.png"}) << c.name;
  }
}

// The rename is made durable too: the target's folder is synced after it, and an I/O error
// doing so is said (the new file is then in place, but might not survive a crash).
TEST(AtomicWrite, TheFolderIsSyncedAfterTheRename) {
  test::ScratchDir dir;
  const std::string target = dir.file("out.png");
  test::FaultyFileOps ops;
  write_file_atomically(target, bytes_of("new"), ops);
  EXPECT_EQ(ops.folders_synced, std::vector<std::string>{dir.path()});
  ops.sync_folder_error = EIO;
  const std::string message = failure_of(target, "newer", ops);
  EXPECT_NE(message.find("folder could not be synced"), std::string::npos) << message;
  EXPECT_EQ(file_text(target), "newer");
  ops.sync_folder_error = EINVAL;  // a filesystem without folder sync: nothing to say
  EXPECT_EQ(failure_of(target, "newest", ops), "");
}

TEST(AtomicWrite, AFolderThatCannotHoldTheTemporaryIsAnError) {
  test::ScratchDir dir;
  const std::string message = failure_of(dir.file("no-such-folder/a.png"), "x", system_file_ops());
  EXPECT_NE(message.find("no-such-folder/a.png"), std::string::npos) << message;
  EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
}

// A real full disk: an 8 KiB tmpfs holding a good file, and 64 KiB to write over it. Where
// the test may not mount one, the same case runs on a device FaultyFileOps fills at 8 KiB.
TEST(AtomicWrite, ARealFullDiskKeepsTheOldFile) {
  test::SmallDisk disk(8192);
  test::ScratchDir dir;
  const std::string target = disk.mounted() ? disk.file("a.png") : dir.file("a.png");
  { std::ofstream(target) << "the previous good image"; }
  test::FaultyFileOps simulated;
  simulated.capacity = 8192;
  const FileOps& ops = disk.mounted() ? system_file_ops() : simulated;
  const std::string message = failure_of(target, std::string(65536, 'n'), ops);
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
  EXPECT_EQ(file_text(target), "the previous good image");
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(target).parent_path()))
    left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"a.png"});
}
