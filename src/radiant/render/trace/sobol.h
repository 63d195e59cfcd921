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

// Two 32-bit reversals in one 64-bit one: the low half of the result is a reversed, the high
// half b reversed (the same instructions as one 32-bit reversal).
constexpr std::uint64_t reverse_bits_pair(std::uint32_t a, std::uint32_t b) {
  std::uint64_t v = (std::uint64_t(a) << 32) | b;
  v = ((v >> 1) & 0x5555555555555555ull) | ((v & 0x5555555555555555ull) << 1);
  v = ((v >> 2) & 0x3333333333333333ull) | ((v & 0x3333333333333333ull) << 2);
  v = ((v >> 4) & 0x0F0F0F0F0F0F0F0Full) | ((v & 0x0F0F0F0F0F0F0F0Full) << 4);
  return __builtin_bswap64(v);
}

// Sobol dimension 0 is the van der Corput sequence; dimension 1 has the Pascal matrix mod 2
// as its generator.
inline std::uint32_t sobol_dimension0(std::uint32_t index) { return reverse_bits(index); }
// The product is linear over GF(2), so it is the XOR of four byte-indexed tables of column
// sums (4 KiB): the same bits as the bit-serial loop without its 32 unpredictable branches
// (scrambled indices use all 32 bits; the loop was a third of a path-traced sample's time).
// Reversal is linear too, so the tables take the index bit-reversed and hold the reversed
// sums: the scramble below works on reversed values, and both reversals it would need cancel.
struct SobolDimension1Tables {
  std::uint32_t byte[4][256];
};
constexpr SobolDimension1Tables make_sobol_dimension1_reversed_tables() {
  SobolDimension1Tables t{};
  std::uint32_t column[32] = {};  // column k: the contribution of index bit k
  std::uint32_t v = 1u << 31;
  for (int k = 0; k < 32; ++k, v ^= v >> 1) column[k] = v;
  for (int b = 0; b < 4; ++b)
    for (std::uint32_t value = 0; value < 256; ++value) {
      std::uint32_t r = 0;
      for (int j = 0; j < 8; ++j)  // bit 8b + j of the reversed index is index bit 31 - 8b - j
        if ((value >> j) & 1u) r ^= column[31 - (8 * b + j)];
      t.byte[b][value] = reverse_bits(r);
    }
  return t;
}
inline constexpr SobolDimension1Tables kSobolDimension1Reversed = make_sobol_dimension1_reversed_tables();

// reverse_bits(dimension 1 of index), from reverse_bits(index).
inline std::uint32_t sobol_dimension1_reversed(std::uint32_t reversed_index) {
  const auto& t = kSobolDimension1Reversed.byte;
  return t[0][reversed_index & 0xFFu] ^ t[1][(reversed_index >> 8) & 0xFFu] ^
         t[2][(reversed_index >> 16) & 0xFFu] ^ t[3][reversed_index >> 24];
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

// The shuffled index of a sample for one dimension pair, bit-reversed, from the index's
// reversed bits: a nested uniform scramble of the index ("padding" the pairs against each
// other).
inline std::uint32_t shuffled_index_reversed(std::uint32_t reversed_index, std::uint32_t seed) {
  return laine_karras_permutation(reversed_index, seed);
}

// First coordinate only. Dimension 0 is reverse_bits(i), and owen_scramble starts by reversing
// again, so the two reversals cancel.
inline float owen_sobol_1d(std::uint32_t reversed_index, PairSeeds s) {
  const std::uint32_t i = reverse_bits(shuffled_index_reversed(reversed_index, s.shuffle));
  return to_unit_float(reverse_bits(laine_karras_permutation(i, s.x)));
}

// Point `index` (given bit-reversed) of the scrambled sequence of one dimension pair. Each
// coordinate is scrambled in reversed form; one 64-bit reversal turns both back.
inline void owen_sobol_2d(std::uint32_t reversed_index, PairSeeds s, float& x, float& y) {
  const std::uint32_t r = shuffled_index_reversed(reversed_index, s.shuffle);
  const std::uint64_t xy = reverse_bits_pair(laine_karras_permutation(reverse_bits(r), s.x),
                                             laine_karras_permutation(sobol_dimension1_reversed(r), s.y));
  x = to_unit_float(std::uint32_t(xy));
  y = to_unit_float(std::uint32_t(xy >> 32));
}

}  // namespace radiant::trace
