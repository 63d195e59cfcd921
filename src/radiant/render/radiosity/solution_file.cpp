#include "radiant/render/radiosity/solution_file.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "radiant/image/atomic_write.h"

namespace radiant::radiosity {
namespace {

constexpr char kMagic[8] = {'R', 'A', 'D', 'S', 'O', 'L', 'N', '2'};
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
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out.write(kMagic, sizeof kMagic);
    out.write(reinterpret_cast<const char*>(&header), sizeof header);
    const auto& log = elements.refinement_log;
    const std::uint32_t passes = std::uint32_t(log.size());
    const std::int32_t level = elements.refinement_max_level;
    out.write(reinterpret_cast<const char*>(&passes), sizeof passes);
    out.write(reinterpret_cast<const char*>(&level), sizeof level);
    for (const auto& ids : log) {
      const std::uint64_t count = ids.size();
      out.write(reinterpret_cast<const char*>(&count), sizeof count);
      out.write(reinterpret_cast<const char*>(ids.data()), std::streamsize(ids.size() * sizeof(std::uint32_t)));
    }
    for (const auto* values : {&solution.radiosity, &solution.irradiance})
      out.write(reinterpret_cast<const char*>(values->data()), std::streamsize(values->size() * sizeof(Rgb)));
    if (!out.flush()) throw std::runtime_error("cannot write the radiosity solution");
  });
}

Solution load_solution(const std::string& path, Elements& elements) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the radiosity solution");
  char magic[8];
  Header header;
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw std::runtime_error(path + ": not a Radiant radiosity solution");
  if (!in.read(reinterpret_cast<char*>(&header), sizeof header))
    throw std::runtime_error(path + ": truncated radiosity solution");
  std::uint32_t passes = 0;
  std::int32_t level = 0;
  if (!in.read(reinterpret_cast<char*>(&passes), sizeof passes) || !in.read(reinterpret_cast<char*>(&level), sizeof level))
    throw std::runtime_error(path + ": truncated radiosity solution");
  if (passes > kMaxPasses || level < 0 || level > 16) throw std::runtime_error(path + ": corrupt radiosity solution");
  for (std::uint32_t pass = 0; pass < passes; ++pass) {
    std::uint64_t count = 0;
    if (!in.read(reinterpret_cast<char*>(&count), sizeof count)) throw std::runtime_error(path + ": truncated radiosity solution");
    if (count > elements.size()) throw std::runtime_error(path + ": the solution was made for other elements");
    std::vector<std::uint32_t> ids(count);
    if (!in.read(reinterpret_cast<char*>(ids.data()), std::streamsize(count * sizeof(std::uint32_t))))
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
                             std::to_string(elements.size()) + ")");
  Solution s;
  s.ambient = header.ambient;
  s.radiosity.resize(elements.size());
  s.irradiance.resize(elements.size());
  s.unshot.assign(elements.size(), Rgb(0));
  for (auto* values : {&s.radiosity, &s.irradiance})
    if (!in.read(reinterpret_cast<char*>(values->data()), std::streamsize(values->size() * sizeof(Rgb))))
      throw std::runtime_error(path + ": truncated radiosity solution");
  return s;
}

}  // namespace radiant::radiosity
