#include "radiant/material/material_choice.h"

#include <string>

namespace radiant {

std::string composite_problem(const std::vector<Material>& all) {
  const int n = static_cast<int>(all.size());
  // 0 unvisited, 1 on the current path, 2 done: a depth-first search for cycles.
  std::vector<int> state(all.size(), 0);
  std::string problem;
  auto visit = [&](auto& self, int i) -> bool {
    if (state[std::size_t(i)] == 2) return true;
    if (state[std::size_t(i)] == 1) {
      problem = "material '" + all[std::size_t(i)].name + "' contains itself";
      return false;
    }
    state[std::size_t(i)] = 1;
    const Material& m = all[std::size_t(i)];
    if (m.composite()) {
      for (const int part : {m.parts.a, m.parts.b}) {
        if (part < 0 || part >= n) {
          problem = "material '" + m.name + "' names a part that does not exist";
          return false;
        }
        if (!self(self, part)) return false;
      }
    }
    state[std::size_t(i)] = 2;
    return true;
  };
  for (int i = 0; i < n; ++i)
    if (!visit(visit, i)) return problem;
  return "";
}

}  // namespace radiant
