// Saving a solution and showing it again without solving.

#include "radiant/render/radiosity/solution_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "radiosity_test_scenes.h"

using namespace radiant;
using namespace radiant::radiosity;

namespace {
std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string(name) + "-" + std::to_string(::getpid()))).string();
}
}  // namespace

TEST(SolutionFile, ALoadedSolutionIsTheSavedOne) {
  Elements el = make_elements(test::closed_cube(1, Rgb(0.5f)), {.element_size = 0.5f});
  Solution s;
  for (std::size_t i = 0; i < el.size(); ++i) {
    s.radiosity.push_back(Rgb(float(i), 0.5f, 2.0f));
    s.irradiance.push_back(Rgb(0.25f, float(i) * 3, 1));
  }
  s.ambient = Rgb(0.1f, 0.2f, 0.3f);
  const std::string path = temp_path("radiant-solution");
  save_solution(path, el, s);
  const Solution loaded = load_solution(path, el);
  EXPECT_EQ(loaded.radiosity, s.radiosity);
  EXPECT_EQ(loaded.irradiance, s.irradiance);
  EXPECT_EQ(loaded.ambient, s.ambient);
  EXPECT_FALSE(loaded.interrupted);
  std::filesystem::remove(path);
}

// A solution saved from an interrupted solve says so when loaded, with how far it got (issue
// 14: it was saved without a mark and shown later as if converged).
TEST(SolutionFile, AnInterruptedSolveIsKnownAsOneWhenLoaded) {
  Elements el = make_elements(test::closed_cube(1, Rgb(0.5f)), {.element_size = 0.5f});
  Solution s;
  s.radiosity.assign(el.size(), Rgb(1));
  s.irradiance.assign(el.size(), Rgb(2));
  s.steps = 17;
  s.unshot_fraction = 0.25;
  s.interrupted = true;
  const std::string path = temp_path("radiant-interrupted-solution");
  save_solution(path, el, s);
  const Solution loaded = load_solution(path, el);
  EXPECT_TRUE(loaded.interrupted);
  EXPECT_EQ(loaded.steps, 17u);
  EXPECT_EQ(loaded.unshot_fraction, 0.25);
  std::filesystem::remove(path);
}

TEST(SolutionFile, ASolutionForOtherElementsOrATruncatedFileIsRefused) {
  Elements coarse = make_elements(test::closed_cube(1, Rgb(0.5f)), {.element_size = 0.5f});
  Elements fine = make_elements(test::closed_cube(1, Rgb(0.5f)), {.element_size = 0.25f});
  ASSERT_NE(coarse.size(), fine.size());
  Solution s;
  s.radiosity.assign(coarse.size(), Rgb(1));
  s.irradiance.assign(coarse.size(), Rgb(1));
  const std::string path = temp_path("radiant-solution-other");
  save_solution(path, coarse, s);
  EXPECT_THROW(load_solution(path, fine), std::runtime_error);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 4);
  EXPECT_THROW(load_solution(path, coarse), std::runtime_error);
  std::ofstream(path) << "not a solution";
  EXPECT_THROW(load_solution(path, coarse), std::runtime_error);
  std::filesystem::remove(path);
}

// One flipped bit anywhere in a saved solution is caught by its checksum, with a message
// that says so, instead of showing garbage radiosities.
TEST(SolutionFile, AFlippedBitIsRefusedAsDamaged) {
  Elements el = make_elements(test::closed_cube(1, Rgb(0.5f)), {.element_size = 0.5f});
  Solution s;
  s.radiosity.assign(el.size(), Rgb(1));
  s.irradiance.assign(el.size(), Rgb(2));
  const std::string path = temp_path("radiant-solution-damaged");
  save_solution(path, el, s);
  const auto size = std::filesystem::file_size(path);
  for (const auto offset : {std::uintmax_t(20), size / 2, size - 10}) {
    save_solution(path, el, s);
    {
      std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
      f.seekg(std::streamoff(offset));
      const char c = char(f.get());
      f.seekp(std::streamoff(offset));
      f.put(char(c ^ 0x10));
    }
    try {
      load_solution(path, el);
      ADD_FAILURE() << "a solution damaged at byte " << offset << " was loaded";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(path);
}
