#include "radiant/render/radiosity/solution_file.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "radiant/image/atomic_write.h"
#include "radiant/util/binary_file.h"

namespace radiant::radiosity {
namespace {

// Version 3 ends with a CRC-32 of everything before it (util/binary_file.h); version 4 adds
// how the solve ended (steps, unshot fraction, interrupted), so that a solution saved from an
// interrupted solve is known as one when it is loaded.
constexpr char kMagic[8] = {'R', 'A', 'D', 'S', 'O', 'L', 'N', '4'};
constexpr std::uint32_t kMaxPasses = 64;

struct Header {
  std::uint64_t elements = 0;
  float element_size = 0;
  float total_area = 0;
  Rgb ambient;
};

Header header_of(const Elements& elements, const Solution& solution) {
  return {elements.size(), elements.element_size, elements.total_area(), solution.ambient};
}

}  // namespace

void save_solution(const std::string& path, const Elements& elements, const Solution& solution) {
  const Header header = header_of(elements, solution);
  BinaryWriter out;
  out.bytes(kMagic, sizeof kMagic);
  out.value(header);
  out.value(std::uint64_t(solution.steps));
  out.value(solution.unshot_fraction);
  out.value(std::uint32_t(solution.interrupted ? 1 : 0));
  const auto& log = elements.refinement_log;
  out.value(std::uint32_t(log.size()));
  out.value(std::int32_t(elements.refinement_max_level));
  for (const auto& ids : log) {
    out.value(std::uint64_t(ids.size()));
    out.values(ids);
  }
  out.values(solution.radiosity);
  out.values(solution.irradiance);
  write_file_atomically(path, out.finish());
}

Solution load_solution(const std::string& path, Elements& elements) {
  // At most 64 refinement passes each naming at most every element, then two values per
  // element: a larger file is not a solution for these elements (checked before reading it).
  const std::uint64_t n = elements.size();
  const std::uint64_t largest = 1024 + kMaxPasses * (8 + 4 * 4 * n) + 2 * n * sizeof(Rgb) * 4;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > largest)
    throw std::runtime_error(path + ": " + std::to_string(size) + " bytes is far more than a radiosity solution of " +
                             std::to_string(n) + " elements");
  std::vector<std::byte> file;
  try {
    file = read_binary_file(path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": cannot read the radiosity solution: " + e.what());
  }
  char magic[8] = {};
  if (file.size() >= sizeof magic) std::memcpy(magic, file.data(), sizeof magic);
  if (std::memcmp(magic, kMagic, 7) == 0 && magic[7] != kMagic[7])
    throw std::runtime_error(path + ": a radiosity solution of an older format (version " + std::string(1, magic[7]) +
                             "); solve again to save it in this one");
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) throw std::runtime_error(path + ": not a Radiant radiosity solution");
  if (!checksum_holds(file))
    throw std::runtime_error(path + ": damaged radiosity solution (its checksum does not match its contents)");
  BinaryReader in(file);
  in.bytes(magic, sizeof magic);
  Header header;
  std::uint64_t steps = 0;
  double unshot_fraction = 0;
  std::uint32_t interrupted = 0;
  if (!in.value(header) || !in.value(steps) || !in.value(unshot_fraction) || !in.value(interrupted))
    throw std::runtime_error(path + ": truncated radiosity solution");
  if (interrupted > 1 || !(unshot_fraction >= 0)) throw std::runtime_error(path + ": corrupt radiosity solution");
  std::uint32_t passes = 0;
  std::int32_t level = 0;
  if (!in.value(passes) || !in.value(level))
    throw std::runtime_error(path + ": truncated radiosity solution");
  if (passes > kMaxPasses || level < 0 || level > 16) throw std::runtime_error(path + ": corrupt radiosity solution");
  for (std::uint32_t pass = 0; pass < passes; ++pass) {
    std::uint64_t count = 0;
    if (!in.value(count)) throw std::runtime_error(path + ": truncated radiosity solution");
    if (count > elements.size()) throw std::runtime_error(path + ": the solution was made for other elements");
    std::vector<std::uint32_t> ids(count);
    if (!in.values(ids))
      throw std::runtime_error(path + ": truncated radiosity solution");
    std::vector<bool> split(elements.size(), false);
    for (const std::uint32_t id : ids) {
      if (id >= elements.size()) throw std::runtime_error(path + ": the solution was made for other elements");
      split[id] = true;
    }
    refine_elements(elements, split, level);
  }
  if (header.elements != elements.size() || header.element_size != elements.element_size ||
      header.total_area != elements.total_area())
    throw std::runtime_error(path + ": the solution was made for other elements (" +
                             std::to_string(header.elements) + " elements, this scene meshes into " +
                             std::to_string(elements.size()) +
                             "; give the --element-size, --max-elements and --solver it was solved with)");
  Solution s;
  s.ambient = header.ambient;
  s.steps = static_cast<std::size_t>(steps);
  s.unshot_fraction = unshot_fraction;
  s.interrupted = interrupted == 1;
  s.radiosity.resize(elements.size());
  s.irradiance.resize(elements.size());
  s.unshot.assign(elements.size(), Rgb(0));
  if (!in.values(s.radiosity) || !in.values(s.irradiance) || in.remaining() != 0)
    throw std::runtime_error(path + ": the radiosity solution has the wrong length for its elements");
  return s;
}

}  // namespace radiant::radiosity
