#include "radiant/light/piecewise_constant.h"

#include <algorithm>
#include <cmath>

namespace radiant {

Distribution1D::Distribution1D(const std::vector<float>& weights) : func_(weights), cdf_(weights.size() + 1) {
  const std::size_t n = func_.size();
  // Accumulate in double: a million-pixel map would otherwise lose the small bins.
  std::vector<double> sums(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) sums[i + 1] = sums[i] + double(func_[i]);
  const double total = sums[n];
  integral_ = n > 0 ? float(total / double(n)) : 0;
  for (std::size_t i = 0; i <= n; ++i)
    cdf_[i] = total > 0 ? float(sums[i] / total) : float(double(i) / double(n));
  if (total == 0) {
    std::fill(func_.begin(), func_.end(), 1.0f);
    integral_ = 1;
  }
  cdf_[n] = 1;
}

std::size_t Distribution1D::find_bin(float u) const {
  // Last i with cdf_[i] <= u, skipping empty bins (cdf_[i] == cdf_[i + 1]) by construction.
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
  const std::size_t i = std::size_t(std::max<std::ptrdiff_t>(0, (it - cdf_.begin()) - 1));
  return std::min(i, func_.size() - 1);
}

std::size_t Distribution1D::sample_discrete(float u, float* pmf_out, float* u_remapped) const {
  const std::size_t i = find_bin(u);
  const float width = cdf_[i + 1] - cdf_[i];
  if (pmf_out) *pmf_out = width;
  if (u_remapped) *u_remapped = width > 0 ? std::min((u - cdf_[i]) / width, 0x1.fffffep-1f) : 0;
  return i;
}

float Distribution1D::pmf(std::size_t i) const { return i < func_.size() ? cdf_[i + 1] - cdf_[i] : 0; }

float Distribution1D::sample_continuous(float u, float* pdf_out, std::size_t* bin) const {
  const std::size_t i = find_bin(u);
  const float width = cdf_[i + 1] - cdf_[i];
  const float du = width > 0 ? (u - cdf_[i]) / width : 0;
  if (pdf_out) *pdf_out = integral_ > 0 ? func_[i] / integral_ : 0;
  if (bin) *bin = i;
  return std::min((float(i) + du) / float(func_.size()), 0x1.fffffep-1f);
}

float Distribution1D::pdf(float x) const {
  if (func_.empty() || !(x >= 0 && x < 1)) return 0;
  const std::size_t i = std::min(std::size_t(x * float(func_.size())), func_.size() - 1);
  return integral_ > 0 ? func_[i] / integral_ : 0;
}

Distribution2D::Distribution2D(const std::vector<float>& weights, int cols, int rows) {
  std::vector<float> row_integrals(static_cast<std::size_t>(rows));
  conditional_.reserve(std::size_t(rows));
  for (int r = 0; r < rows; ++r) {
    const auto first = weights.begin() + std::ptrdiff_t(r) * cols;
    conditional_.emplace_back(std::vector<float>(first, first + cols));
    // An all-zero row becomes uniform inside, but the marginal gives it no probability.
    const bool empty = std::all_of(first, first + cols, [](float w) { return w == 0; });
    row_integrals[std::size_t(r)] = empty ? 0 : conditional_.back().integral();
  }
  marginal_ = Distribution1D(row_integrals);
}

Vec2 Distribution2D::sample(Vec2 u, float* pdf_out) const {
  float pdf_v = 0, pdf_u = 0;
  std::size_t row = 0;
  const float v = marginal_.sample_continuous(u.y, &pdf_v, &row);
  const float x = conditional_[row].sample_continuous(u.x, &pdf_u);
  if (pdf_out) *pdf_out = pdf_v * pdf_u;
  return {x, v};
}

float Distribution2D::pdf(Vec2 uv) const {
  const float pv = marginal_.pdf(uv.y);
  if (pv == 0) return 0;
  const std::size_t rows = conditional_.size();
  const std::size_t row = std::min(std::size_t(uv.y * float(rows)), rows - 1);
  return pv * conditional_[row].pdf(uv.x);
}

}  // namespace radiant
