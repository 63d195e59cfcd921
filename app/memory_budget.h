#pragma once
// Refusing a render that would not fit in memory, before allocating it, instead of being
// killed part-way (docs/reliability.md). The estimate counts the large buffers: films,
// sample buffers, shadow maps, elements, and the copies made to write the image.

#include <cstdint>
#include <string>

namespace radiant::app {

// The machine's physical memory in bytes (0 if it cannot be told).
std::uint64_t physical_memory_bytes();

// Throws std::invalid_argument saying what needs how much when `needed` exceeds `limit`
// (bytes): "--size 16384x16384 with --supersample 2 needs about 30.1 GiB, more than
// --max-memory (17.9 GiB, 3/4 of this machine's memory)".
void check_memory(std::uint64_t needed, std::uint64_t limit, bool limit_is_default, const std::string& what);

// The limit --max-memory GIB sets (0: the default, three quarters of physical memory).
std::uint64_t memory_limit_bytes(double max_memory_gib);

}  // namespace radiant::app
