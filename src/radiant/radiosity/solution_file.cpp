#include "radiant/radiosity/solution_file.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "radiant/image/atomic_write.h"

namespace radiant::radiosity {
namespace {

constexpr char kMagic[8] = {'R', 'A', 'D', 'S', 'O', 'L', 'N', '1'};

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
    for (const auto* values : {&solution.radiosity, &solution.irradiance})
      out.write(reinterpret_cast<const char*>(values->data()), std::streamsize(values->size() * sizeof(Rgb)));
    if (!out.flush()) throw std::runtime_error("cannot write the radiosity solution");
  });
}

Solution load_solution(const std::string& path, const Elements& elements) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the radiosity solution");
  char magic[8];
  Header header;
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw std::runtime_error(path + ": not a Radiant radiosity solution");
  if (!in.read(reinterpret_cast<char*>(&header), sizeof header))
    throw std::runtime_error(path + ": truncated radiosity solution");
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
