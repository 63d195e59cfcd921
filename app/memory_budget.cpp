#include "memory_budget.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace radiant::app {

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : 0;
}

std::uint64_t memory_limit_bytes(double max_memory_gib) {
  if (max_memory_gib > 0) return std::uint64_t(max_memory_gib * double(1ull << 30));
  const std::uint64_t physical = physical_memory_bytes();
  return physical > 0 ? physical / 4 * 3 : ~std::uint64_t(0);
}

void check_memory(std::uint64_t needed, std::uint64_t limit, bool limit_is_default, const std::string& what) {
  if (needed <= limit) return;
  const double gib = double(1ull << 30);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s needs about %.1f GiB, more than --max-memory (%.1f GiB%s); give a larger --max-memory to try anyway",
                what.c_str(), double(needed) / gib, double(limit) / gib,
                limit_is_default ? ", 3/4 of this machine's memory" : "");
  throw std::invalid_argument(buf);
}

}  // namespace radiant::app
