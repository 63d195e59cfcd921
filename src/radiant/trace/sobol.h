#pragma once
// Owen-scrambled Sobol points in two dimensions, shuffled per dimension pair: the
// hash-based construction of Burley, "Practical Hash-based Owen Scrambling" (JCGT 2020).
//
// The first two Sobol dimensions form a (0,2)-sequence: every prefix of 2^k points puts one
// point in each of any 2^k elementary boxes of the unit square. Nested uniform (Owen)
// scrambling keeps that and removes the lattice structure; scrambling the sample index with
// a different seed per dimension pair decorrelates the pairs ("padding").

#include <cstdint>

namespace radiant::trace {

// Bits within each byte, then the bytes with one bswap.
constexpr std::uint32_t reverse_bits(std::uint32_t v) {
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0F0F0F0Fu) | ((v & 0x0F0F0F0Fu) << 4);
  return __builtin_bswap32(v);
}

// Sobol dimension 0 is the van der Corput sequence; dimension 1 has the Pascal matrix mod 2
// as its generator.
inline std::uint32_t sobol_dimension0(std::uint32_t index) { return reverse_bits(index); }
// The product is linear over GF(2), so it is the XOR of four byte-indexed tables of column
// sums (4 KiB): the same bits as the bit-serial loop without its 32 unpredictable branches
// (scrambled indices use all 32 bits; the loop was a third of a path-traced sample's time).
struct SobolDimension1Tables {
  std::uint32_t byte[4][256];
};
constexpr SobolDimension1Tables make_sobol_dimension1_tables() {
  SobolDimension1Tables t{};
  std::uint32_t column[32] = {};
  std::uint32_t v = 1u << 31;
  for (int k = 0; k < 32; ++k, v ^= v >> 1) column[k] = v;
  for (int b = 0; b < 4; ++b)
    for (std::uint32_t value = 0; value < 256; ++value) {
      std::uint32_t r = 0;
      for (int j = 0; j < 8; ++j)
        if ((value >> j) & 1u) r ^= column[8 * b + j];
      t.byte[b][value] = r;
    }
  return t;
}
inline constexpr SobolDimension1Tables kSobolDimension1 = make_sobol_dimension1_tables();

// Dimension 1 with its bits already reversed (reversal is linear over GF(2), so the tables
// can hold reversed column sums): the Owen scramble below starts by reversing, and the two
// reversals cancel.
constexpr SobolDimension1Tables reversed_tables(SobolDimension1Tables t) {
  for (auto& b : t.byte)
    for (auto& v : b) v = reverse_bits(v);
  return t;
}
inline constexpr SobolDimension1Tables kSobolDimension1Reversed = reversed_tables(kSobolDimension1);

inline std::uint32_t sobol_dimension1_reversed(std::uint32_t index) {
  const auto& t = kSobolDimension1Reversed.byte;
  return t[0][index & 0xFFu] ^ t[1][(index >> 8) & 0xFFu] ^ t[2][(index >> 16) & 0xFFu] ^ t[3][index >> 24];
}

// A nested uniform scramble of the bits of x, most significant first: flipping each bit
// depends only on the bits above it, as Owen's scrambling requires. The hash is Laine and
// Karras's, with the constants Burley's paper gives. It works on bit-reversed values: callers
// that hold reversed values skip a pair of reversals that would cancel.
inline std::uint32_t laine_karras_permutation(std::uint32_t x, std::uint32_t seed) {
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}
inline std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

inline std::uint64_t hash64(std::uint32_t seed, std::uint32_t v) {
  std::uint64_t h = (std::uint64_t(seed) << 32) | v;
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  return h;
}

// The three scramble seeds of one dimension pair (index shuffle, first and second coordinate)
// from one 64-bit hash: its two halves, and their xor, which is independent of either half
// alone. One hash per pair instead of one per seed (with the reversed tables above: 1.08x on
// the path-traced Cornell box, docs/BENCHMARKS.md).
struct PairSeeds {
  std::uint32_t shuffle, x, y;
};
inline PairSeeds pair_seeds(std::uint32_t pixel_seed, std::uint32_t pair) {
  const std::uint64_t h = hash64(pixel_seed, pair);
  const auto lo = std::uint32_t(h), hi = std::uint32_t(h >> 32);
  return {lo, hi, lo ^ hi};
}

inline float to_unit_float(std::uint32_t bits) { return float(bits >> 8) * 0x1p-24f; }

// The shuffled index of a sample for one dimension pair, from the index's reversed bits: a
// nested uniform scramble of the index ("padding" the pairs against each other).
inline std::uint32_t shuffled_index(std::uint32_t reversed_index, std::uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reversed_index, seed));
}

// First coordinate only. Dimension 0 is reverse_bits(i), and owen_scramble starts by reversing
// again, so the two reversals cancel.
inline float owen_sobol_1d(std::uint32_t reversed_index, PairSeeds s) {
  const std::uint32_t i = shuffled_index(reversed_index, s.shuffle);
  return to_unit_float(reverse_bits(laine_karras_permutation(i, s.x)));
}

// Point `index` (given bit-reversed) of the scrambled sequence of one dimension pair.
inline void owen_sobol_2d(std::uint32_t reversed_index, PairSeeds s, float& x, float& y) {
  const std::uint32_t i = shuffled_index(reversed_index, s.shuffle);
  x = to_unit_float(reverse_bits(laine_karras_permutation(i, s.x)));
  y = to_unit_float(reverse_bits(laine_karras_permutation(sobol_dimension1_reversed(i), s.y)));
}

}  // namespace radiant::trace
