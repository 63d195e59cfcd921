#pragma once
// Piecewise-constant distributions on [0, 1) and [0, 1)^2, sampled by inverting their
// cumulative sums: the discrete choice of a triangle by area, and the importance sampling of
// an environment map by its pixels.

#include <cstddef>
#include <vector>

#include "radiant/math/vec.h"

namespace radiant {

class Distribution1D {
 public:
  Distribution1D() = default;
  // Weights must be non-negative and finite; if they are all zero the distribution is uniform.
  explicit Distribution1D(const std::vector<float>& weights);

  std::size_t size() const { return func_.size(); }
  // The mean of the weights: the integral of the step function over [0, 1).
  float integral() const { return integral_; }

  // Bin i with probability w_i / sum(w); *u_remapped is u stretched back to [0, 1) within
  // the bin, so one number serves both choices.
  std::size_t sample_discrete(float u, float* pmf = nullptr, float* u_remapped = nullptr) const;
  float pmf(std::size_t i) const;

  // x in [0, 1) with density func(x) / integral.
  float sample_continuous(float u, float* pdf = nullptr, std::size_t* bin = nullptr) const;
  float pdf(float x) const;

 private:
  std::size_t find_bin(float u) const;  // the i with cdf_[i] <= u < cdf_[i + 1]

  std::vector<float> func_;
  std::vector<float> cdf_;  // size() + 1 entries, cdf_[0] = 0, cdf_.back() = 1
  float integral_ = 0;
};

// A density on [0,1)^2 from a rows x cols grid of weights (row-major, row 0 at v = 0):
// a marginal over rows, then the conditional within the chosen row.
class Distribution2D {
 public:
  Distribution2D() = default;
  Distribution2D(const std::vector<float>& weights, int cols, int rows);

  // (u, v) with density func(u, v) / integral.
  Vec2 sample(Vec2 u, float* pdf) const;
  float pdf(Vec2 uv) const;
  float integral() const { return marginal_.integral(); }

 private:
  std::vector<Distribution1D> conditional_;  // one per row
  Distribution1D marginal_;
};

}  // namespace radiant
