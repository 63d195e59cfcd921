#include "radiant/render/radiosity/solver.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "radiant/math/rng.h"
#include "radiant/render/radiosity/form_factors.h"
#include "radiant/render/radiosity/hierarchical.h"
#include "radiant/util/interrupt.h"
#include "radiant/util/progress_bar.h"

namespace radiant::radiosity {
namespace {

double channel_sum(Rgb c) { return double(c.r) + double(c.g) + double(c.b); }

// The form factors one method gives, behind one interface for both solvers.
class FormFactors {
 public:
  FormFactors(const Elements& elements, const SolveOptions& options) : elements_(elements), options_(options) {
    if (options.form_factors == FormFactorMethod::kHemicube) {
      hemicube_.emplace(options.hemicube_resolution);
    } else {
      accel_ = std::make_unique<trace::EmbreeScene>(elements.scene);
      ray_.emplace(elements, *accel_, options.visibility_rays);
    }
  }

  // F_jp for every receiver element j, towards the shooting patch p, for shot number `shot`;
  // 0 for p's own elements.
  void column(std::uint32_t p, std::uint64_t shot, std::vector<float>& out) {
    const std::size_t n = elements_.size();
    const Patch& patch = elements_.patches[p];
    out.resize(n);
    if (hemicube_) {
      hemicube_->row(elements_, patch, turn(shot), out);
      tbb::parallel_for(std::size_t(0), n, [&](std::size_t j) {
        const float aj = elements_.elements[j].area;
        out[j] = aj > 0 ? out[j] * patch.area / aj : 0;
      });
    } else {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 64), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t j = r.begin(); j < r.end(); ++j) {
          Rng rng(mix_bits(options_.seed ^ (shot << 32) ^ j), p);
          out[j] = (*ray_)(std::uint32_t(j), patch, rng);
        }
      });
    }
    for (std::uint32_t k = 0; k < patch.count; ++k) out[patch.first + k] = 0;
  }

  // F_jp for every patch p, from element j (a gathering row over patches).
  void patch_row(std::uint32_t j, std::vector<float>& out) {
    out.assign(elements_.patches.size(), 0.0f);
    if (hemicube_) {
      std::vector<float> row;
      hemicube_->row(elements_, j, turn(j), row);
      for (std::size_t k = 0; k < row.size(); ++k) out[elements_.elements[k].patch] += row[k];
    } else {
      for (std::size_t p = 0; p < out.size(); ++p) {
        Rng rng(mix_bits(options_.seed ^ (std::uint64_t(j) << 32) ^ p), 2);
        out[p] = p == elements_.elements[j].patch ? 0 : (*ray_)(j, elements_.patches[p], rng);
      }
    }
  }

  // F_ij for every j, from element i (a gathering row).
  void row(std::uint32_t i, std::vector<float>& out) {
    if (hemicube_) {
      hemicube_->row(elements_, i, turn(i), out);
      return;
    }
    out.resize(elements_.size());
    for (std::size_t j = 0; j < out.size(); ++j) {
      Rng rng(mix_bits(options_.seed ^ (std::uint64_t(i) << 32) ^ j), 1);
      out[j] = (*ray_)(i, std::uint32_t(j), rng);
    }
  }

 private:
  float turn(std::uint64_t k) const {
    return float(double(mix_bits(options_.seed * 0x9e3779b97f4a7c15ULL + k) >> 40) * 0x1p-24) * 2 * kPi;
  }

  const Elements& elements_;
  const SolveOptions& options_;
  std::optional<Hemicube> hemicube_;
  std::unique_ptr<trace::EmbreeScene> accel_;
  std::optional<RayCastFormFactors> ray_;
};

// Patches shoot, elements receive: a patch's unshot power is its elements' sum, shot from
// its centroid as one source, so the number of shots follows the patch count however finely
// adaptive refinement has split the receivers.
void progressive(const Elements& el, const SolveOptions& options, Solution& s) {
  const std::size_t n = el.size();
  FormFactors ff(el, options);
  const std::size_t max_shots = options.max_shots > 0 ? options.max_shots : 50 * el.patches.size();
  ProgressBar bar("radiosity", 1.0, options.progress);
  std::vector<float> f;
  std::vector<Rgb> patch_power(el.patches.size());
  for (s.steps = 0; s.steps < max_shots; ++s.steps) {
    tbb::parallel_for(std::size_t(0), el.patches.size(), [&](std::size_t p) {
      const Patch& patch = el.patches[p];
      Rgb sum(0);
      for (std::uint32_t k = patch.first; k < patch.first + patch.count; ++k) sum += s.unshot[k] * el.elements[k].area;
      patch_power[p] = sum;
    });
    std::uint32_t best = 0;
    double best_power = -1, unshot = 0;
    for (std::size_t p = 0; p < patch_power.size(); ++p) {
      const double power = channel_sum(patch_power[p]);
      unshot += power;
      if (power > best_power) best_power = power, best = std::uint32_t(p);
    }
    s.unshot_fraction = unshot / s.emitted_power;
    bar.update(std::min(1.0, std::log(std::max(s.unshot_fraction, 1e-12)) / std::log(options.convergence)));
    if (s.unshot_fraction <= options.convergence || best_power <= 0) break;
    if (interrupt_requested()) {
      s.interrupted = true;
      break;
    }
    const Patch& shooter = el.patches[best];
    const Rgb shoot = patch_power[best] / shooter.area;
    for (std::uint32_t k = shooter.first; k < shooter.first + shooter.count; ++k) s.unshot[k] = Rgb(0);
    ff.column(best, s.steps, f);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t j) {
      if (f[j] <= 0) return;
      const Rgb dh = shoot * f[j];
      const Rgb db = el.elements[j].reflectance * dh;
      s.irradiance[j] += dh;
      s.radiosity[j] += db;
      s.unshot[j] += db;
    });
  }
  bar.finish();
  // The ambient term: the unshot radiosity spread evenly, reflected without end.
  double area = 0;
  Rgb mean_rho(0), unshot(0);
  for (std::size_t j = 0; j < n; ++j) {
    const float a = el.elements[j].area;
    area += a;
    mean_rho += el.elements[j].reflectance * a;
    unshot += s.unshot[j] * a;
  }
  if (area > 0) {
    mean_rho = mean_rho / float(area);
    for (int c = 0; c < 3; ++c) {
      const float m = std::min(mean_rho[c], 0.999f);
      const float value = unshot[c] / float(area) / (1 - m);
      (c == 0 ? s.ambient.r : c == 1 ? s.ambient.g : s.ambient.b) = value;
    }
  }
}

void gauss_seidel(const Elements& el, const SolveOptions& options, Solution& s) {
  const std::size_t n = el.size();
  if (n > options.max_matrix_elements)
    throw std::invalid_argument("Gauss-Seidel stores all " + std::to_string(n) + "^2 form factors; at most " +
                                std::to_string(options.max_matrix_elements) +
                                " elements (use a larger element size or the progressive solver)");
  FormFactors ff(el, options);
  std::vector<float> matrix(n * n);
  {
    ProgressBar bar("form factors", double(n), options.progress);
    std::atomic<std::size_t> done{0};
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
      // Not thread_local: a hemicube row rasterizes in parallel, and a thread waiting for that
      // may run another row meanwhile.
      std::vector<float> row;
      ff.row(std::uint32_t(i), row);
      std::copy(row.begin(), row.end(), matrix.begin() + std::ptrdiff_t(i * n));
      bar.update(double(++done));
    });
    bar.finish();
  }
  for (s.steps = 0; s.steps < std::size_t(options.max_sweeps);) {
    if (interrupt_requested()) {
      s.interrupted = true;
      break;
    }
    double change = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const float* row = &matrix[i * n];
      Rgb gathered(0);
      for (std::size_t j = 0; j < n; ++j)
        if (row[j] > 0) gathered += s.radiosity[j] * row[j];
      const Element& e = el.elements[i];
      const Rgb b = e.exitance + e.reflectance * gathered;
      const Rgb d = b - s.radiosity[i];
      change += e.area * (std::abs(d.r) + std::abs(d.g) + std::abs(d.b));
      s.radiosity[i] = b;
      s.irradiance[i] = gathered;
    }
    ++s.steps;
    s.unshot_fraction = change / s.emitted_power;
    if (s.unshot_fraction <= options.convergence) break;
  }
  std::fill(s.unshot.begin(), s.unshot.end(), Rgb(0));
}

}  // namespace

std::vector<Rgb> Solution::displayed(const Elements& elements) const {
  std::vector<Rgb> out(radiosity.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = radiosity[i] + elements.elements[i].reflectance * ambient;
  return out;
}

Solution solve(const Elements& elements, const SolveOptions& options) {
  if (options.solver == SolverKind::kHierarchical) return solve_hierarchical(elements, options);
  const auto start = std::chrono::steady_clock::now();
  Solution s;
  const std::size_t n = elements.size();
  s.radiosity.resize(n);
  s.irradiance.assign(n, Rgb(0));
  s.unshot.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.radiosity[i] = s.unshot[i] = elements.elements[i].exitance;
    s.emitted_power += elements.elements[i].area * channel_sum(elements.elements[i].exitance);
  }
  if (s.emitted_power > 0 && n > 0) {
    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    arena.execute([&] {
      if (options.solver == SolverKind::kProgressive) progressive(elements, options, s);
      else gauss_seidel(elements, options, s);
    });
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

void regather(const Elements& elements, const SolveOptions& options, const std::vector<Rgb>& patch_radiosity,
              const std::vector<std::uint32_t>& receivers, Solution& solution) {
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    FormFactors ff(elements, options);
    tbb::parallel_for(std::size_t(0), receivers.size(), [&](std::size_t r) {
      const std::uint32_t j = receivers[r];
      // Not thread_local: a hemicube row rasterizes in parallel (see gauss_seidel).
      std::vector<float> row;
      ff.patch_row(j, row);
      Rgb h(0);
      for (std::size_t p = 0; p < row.size(); ++p)
        if (row[p] > 0) h += patch_radiosity[p] * row[p];
      const Element& e = elements.elements[j];
      solution.irradiance[j] = h;
      solution.radiosity[j] = e.exitance + e.reflectance * h;
      solution.unshot[j] = Rgb(0);
    });
  });
}

Rgb absorbed_power(const Elements& elements, const Solution& solution) {
  Rgb sum(0);
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const Element& e = elements.elements[i];
    sum += (Rgb(1) - e.reflectance) * solution.irradiance[i] * e.area;
  }
  return sum;
}

Rgb emitted_power(const Elements& elements) {
  Rgb sum(0);
  for (const auto& e : elements.elements) sum += e.exitance * e.area;
  return sum;
}

}  // namespace radiant::radiosity
