// The texture cache (image/texture_cache.h): pyramids kept out of memory under a limit give
// the same lookups bit for bit, from any number of threads, while the tiles in memory stay
// within the limit; the backing file leaves nothing behind, and a folder or disk that cannot
// hold it is one error naming the texture.

#include "radiant/image/texture_cache.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/scratch_dir.h"
#include "radiant/image/mipmap.h"
#include "radiant/image/tile_cache.h"
#include "radiant/math/rng.h"
#include "support/faulty_file_ops.h"
#include "support/small_disk.h"

namespace radiant {
namespace {

// Sets the cache for one test and puts back no limit afterwards.
class CacheSetting {
 public:
  explicit CacheSetting(std::uint64_t limit_bytes, const std::string& folder = {}, const FileOps* ops = nullptr) {
    TextureCacheSettings s;
    s.limit_bytes = limit_bytes;
    s.folder = folder;
    s.file_ops = ops;
    set_texture_cache(s);
    clear_texture_cache_failure();
  }
  ~CacheSetting() {
    set_texture_cache({});
    clear_texture_cache_failure();
  }
};

// Every texel different, so a texel read from the wrong place shows.
Film noise(int width, int height, std::uint64_t seed) {
  Film f(width, height);
  Rng rng(seed);
  for (Rgb& p : f.pixels()) p = Rgb(rng.next_float(), rng.next_float(), rng.next_float());
  return f;
}

bool same_bits(Rgb a, Rgb b) { return std::memcmp(&a, &b, sizeof(Rgb)) == 0; }

constexpr TextureWrap kWraps[] = {TextureWrap::kRepeat, TextureWrap::kMirror, TextureWrap::kClamp};

// Random lookups of every kind, inside the image, across its edges and far beyond it.
struct Lookup {
  int kind, level;
  Vec2 st;
  float width;
  TextureWrap wrap;
};

Lookup random_lookup(Rng& rng, int levels) {
  Lookup l;
  l.kind = int(rng.next_u32() % 3);
  l.level = int(rng.next_u32() % std::uint32_t(levels));
  const float spread = rng.next_u32() % 8 == 0 ? 2000.0f : 3.0f;
  l.st = {spread * (rng.next_float() - 0.3f), spread * (rng.next_float() - 0.3f)};
  l.width = std::exp2(-12 * rng.next_float());
  l.wrap = kWraps[rng.next_u32() % 3];
  return l;
}

Rgb look_up(const MipMap& m, const Lookup& l) {
  switch (l.kind) {
    case 0: return m.nearest(l.level, l.st, l.wrap);
    case 1: return m.bilinear(l.level, l.st, l.wrap);
    default: return m.trilinear(l.st, l.width, l.wrap);
  }
}

TEST(TextureCache, LookupsAreBitIdenticalUnderATinyLimitThatEvicts) {
  const Film image = noise(300, 200, 1);
  const MipMap in_memory(image);
  ASSERT_EQ(in_memory.tiled_levels(), 0);
  const CacheSetting tiny(8 * kTileBytes);
  const MipMap cached(image, "noise.exr");
  // 300x200, 150x100 and 75x50 are tiled (20 + 6 + 2 tiles); 38x25 and below stay in memory.
  ASSERT_EQ(cached.tiled_levels(), 3);
  ASSERT_EQ(cached.levels(), in_memory.levels());
  const std::uint64_t reads_before = texture_cache_stats().reads;
  Rng rng(2);
  int differ = 0;
  for (int i = 0; i < 200000; ++i) {
    const Lookup l = random_lookup(rng, cached.levels());
    differ += !same_bits(look_up(cached, l), look_up(in_memory, l));
  }
  EXPECT_EQ(differ, 0);
  EXPECT_TRUE(same_bits(cached.mean(), in_memory.mean()));
  // Far more reads than the 28 tiles: the 8 the cache holds were evicted again and again.
  EXPECT_GT(texture_cache_stats().reads - reads_before, 1000u);
  EXPECT_LE(tile_cache().cached_bytes(), 8 * kTileBytes);
  EXPECT_FALSE(texture_cache_failed());
}

TEST(TextureCache, ConcurrentLookupsAgreeAndStayWithinTheLimitPlusTwoTilesPerThread) {
  constexpr int kThreads = 8;
  const std::uint64_t limit = 24 * kTileBytes;
  std::vector<Film> images;
  for (int i = 0; i < 4; ++i) images.push_back(noise(260 + 40 * i, 190, std::uint64_t(10 + i)));
  std::vector<std::unique_ptr<const MipMap>> in_memory, cached;
  for (const Film& f : images) in_memory.push_back(std::make_unique<const MipMap>(f));
  const CacheSetting small(limit);
  for (const Film& f : images) cached.push_back(std::make_unique<const MipMap>(f, "noise.png"));
  const std::uint64_t before = texture_cache_stats().resident_bytes;  // what other tests' threads hold
  reset_texture_cache_peak();
  std::atomic<int> differ{0};
  // More threads than this machine may have cores: contention is what is tested.
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, kThreads);
  tbb::task_arena arena(kThreads);
  arena.execute([&] {
    tbb::parallel_for(0, 64, [&](int task) {
      Rng rng(std::uint64_t(task) + 100);
      for (int i = 0; i < 4000; ++i) {
        const std::size_t t = rng.next_u32() % cached.size();
        const Lookup l = random_lookup(rng, cached[t]->levels());
        if (!same_bits(look_up(*cached[t], l), look_up(*in_memory[t], l))) ++differ;
      }
    });
  });
  EXPECT_EQ(differ.load(), 0);
  const TextureCacheStats stats = texture_cache_stats();
  EXPECT_LE(stats.peak_bytes, before + limit + 2 * kTileBytes * kThreads);
  EXPECT_GT(stats.peak_bytes, before + limit / 2);  // the cache was used, not bypassed
  EXPECT_LE(tile_cache().cached_bytes(), limit);
}

TEST(TextureCache, WithoutALimitEveryLevelStaysInMemory) {
  const std::uint64_t reads = texture_cache_stats().reads;
  const MipMap m(noise(500, 300, 3));
  EXPECT_EQ(m.tiled_levels(), 0);
  for (int l = 0; l < m.levels(); ++l) m.bilinear(l, {0.3f, 0.6f}, TextureWrap::kRepeat);
  EXPECT_EQ(texture_cache_stats().reads, reads);
}

TEST(TextureCache, ImagesOfOneTileStayInMemory) {
  const CacheSetting some(64 * kTileBytes);
  EXPECT_EQ(MipMap(noise(64, 64, 4)).tiled_levels(), 0);
  EXPECT_EQ(MipMap(noise(65, 10, 4)).tiled_levels(), 1);
}

TEST(TextureCache, TheBackingFileLeavesNothingInItsFolder) {
  const test::ScratchDir dir;
  const CacheSetting here(16 * kTileBytes, dir.path().string());
  const MipMap m(noise(400, 400, 5), "big.png");
  ASSERT_GT(m.tiled_levels(), 0);
  EXPECT_EQ(m.bilinear(0, {0.5f, 0.5f}, TextureWrap::kRepeat), MipMap(noise(400, 400, 5)).bilinear(0, {0.5f, 0.5f}, TextureWrap::kRepeat));
  EXPECT_TRUE(dir.entries().empty());
}

TEST(TextureCache, ATextureGoneTakesItsTilesOutOfTheCache) {
  const CacheSetting some(256 * kTileBytes);
  {
    const MipMap m(noise(600, 300, 6), "gone.png");
    for (int i = 0; i < 50; ++i) m.nearest(0, {float(i) / 50, 0.5f}, TextureWrap::kRepeat);
    EXPECT_GT(tile_cache().cached_bytes(), 5 * kTileBytes);
  }
  EXPECT_EQ(tile_cache().cached_bytes(), 0u);
}

std::string error_building(const Film& image, const std::string& name) {
  try {
    const MipMap m(image, name);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(TextureCache, AFolderThatCannotHoldTheFileIsOneErrorNamingTheTexture) {
  const CacheSetting nowhere(16 * kTileBytes, "/nonexistent/radiant-cache");
  const std::string error = error_building(noise(200, 200, 7), "wood.png");
  EXPECT_NE(error.find("texture 'wood.png'"), std::string::npos) << error;
  EXPECT_NE(error.find("/nonexistent/radiant-cache"), std::string::npos) << error;
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  // Small images need no file, and still load.
  EXPECT_EQ(error_building(noise(40, 40, 7), "small.png"), "");
}

// A disk that fills up while the tiles are written: a real 64 KiB tmpfs where the test may
// mount one, and FaultyFileOps failing as a full device does in every case.
TEST(TextureCache, AFullDiskIsOneErrorNamingTheTexture) {
  const Film image = noise(300, 300, 8);
  test::FaultyFileOps full;
  full.capacity = 3 * kTileBytes;
  {
    const CacheSetting faulty(16 * kTileBytes, {}, &full);
    const std::string error = error_building(image, "stone.exr");
    EXPECT_NE(error.find("texture 'stone.exr'"), std::string::npos) << error;
    EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
  }
  const test::SmallDisk disk(64 * 1024);
  if (disk.mounted()) {
    const CacheSetting small(16 * kTileBytes, disk.path().string());
    const std::string error = error_building(image, "stone.exr");
    EXPECT_NE(error.find("texture 'stone.exr'"), std::string::npos) << error;
    EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
  }
}

TEST(TextureCache, ATileThatCannotBeReadBackIsBlackAndRecordedNamingTheTexture) {
  test::FaultyFileOps failing;
  failing.read_error = EIO;
  const CacheSetting faulty(16 * kTileBytes, {}, &failing);
  const MipMap m(noise(300, 300, 9), "lost.png");
  EXPECT_FALSE(texture_cache_failed());
  EXPECT_EQ(m.bilinear(0, {0.5f, 0.5f}, TextureWrap::kRepeat), Rgb(0));
  ASSERT_TRUE(texture_cache_failure());
  EXPECT_NE(texture_cache_failure()->find("texture 'lost.png'"), std::string::npos) << *texture_cache_failure();
  EXPECT_NE(texture_cache_failure()->find("Input/output error"), std::string::npos) << *texture_cache_failure();
}

}  // namespace
}  // namespace radiant
