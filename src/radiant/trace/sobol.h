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

inline std::uint32_t reverse_bits(std::uint32_t v) {
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0F0F0F0Fu) | ((v & 0x0F0F0F0Fu) << 4);
  v = ((v >> 8) & 0x00FF00FFu) | ((v & 0x00FF00FFu) << 8);
  return (v >> 16) | (v << 16);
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

inline std::uint32_t sobol_dimension1(std::uint32_t index) {
  return kSobolDimension1.byte[0][index & 0xFFu] ^ kSobolDimension1.byte[1][(index >> 8) & 0xFFu] ^
         kSobolDimension1.byte[2][(index >> 16) & 0xFFu] ^ kSobolDimension1.byte[3][index >> 24];
}

// A nested uniform scramble of the bits of x, most significant first: flipping each bit
// depends only on the bits above it, as Owen's scrambling requires. The hash is Laine and
// Karras's, with the constants Burley's paper gives.
// On bit-reversed values it is the Laine-Karras permutation itself, which lets callers skip
// a pair of reversals that cancel.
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

inline std::uint32_t hash_combine(std::uint32_t seed, std::uint32_t v) {
  std::uint64_t h = (std::uint64_t(seed) << 32) | v;
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  return std::uint32_t(h);
}

inline float to_unit_float(std::uint32_t bits) { return float(bits >> 8) * 0x1p-24f; }

// The shuffled index of sample `index` for the dimension pair identified by `seed`.
inline std::uint32_t shuffled_index(std::uint32_t index, std::uint32_t seed) {
  return owen_scramble(index, hash_combine(seed, 0x5eedu));
}

// First coordinate only. Dimension 0 is reverse_bits(i), and owen_scramble starts by reversing
// again, so the two reversals cancel.
inline float owen_sobol_1d(std::uint32_t index, std::uint32_t seed) {
  const std::uint32_t i = shuffled_index(index, seed);
  return to_unit_float(reverse_bits(laine_karras_permutation(i, hash_combine(seed, 1))));
}

// Point `index` of the scrambled sequence for one dimension pair, identified by `seed`.
inline void owen_sobol_2d(std::uint32_t index, std::uint32_t seed, float& x, float& y) {
  const std::uint32_t i = shuffled_index(index, seed);
  x = to_unit_float(reverse_bits(laine_karras_permutation(i, hash_combine(seed, 1))));
  y = to_unit_float(owen_scramble(sobol_dimension1(i), hash_combine(seed, 2)));
}

}  // namespace radiant::trace
