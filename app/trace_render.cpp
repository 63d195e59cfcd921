// `radiant render --renderer whitted|direct|path`: the ray tracer's options and its run.

#include <cstdio>
#include <iostream>
#include <string>

#include "option_checks.h"
#include "renderers.h"
#include "radiant/render/trace/trace_renderer.h"

namespace radiant::app {

namespace {

trace::IntegratorKind integrator_kind(const std::string& name) {
  if (name == "whitted") return trace::IntegratorKind::kWhitted;
  if (name == "direct") return trace::IntegratorKind::kDirect;
  return trace::IntegratorKind::kPath;
}

trace::FilterKind filter_kind(const std::string& name) {
  if (name == "box") return trace::FilterKind::kBox;
  if (name == "gaussian") return trace::FilterKind::kGaussian;
  if (name == "point") return trace::FilterKind::kPoint;
  return trace::FilterKind::kTent;
}

}  // namespace

void add_trace_options(CLI::App* r, TraceArgs& a) {
  auto* group = "Ray tracer";
  r->add_option("--time", a.time_limit, "Render for at most this many seconds, progressively")
      ->check(finite_number())->check(CLI::Range(0.0, 1e7))->group(group);
  r->add_option("--filter", a.filter, "Pixel filter: box, tent, gaussian, or point (pixel centres only)")
      ->check(CLI::IsMember({"box", "tent", "gaussian", "point"}))->capture_default_str()->group(group);
  r->add_option("--sampler", a.sampler, "Sample generator: sobol (Owen-scrambled, stratified) or independent")
      ->check(CLI::IsMember({"sobol", "independent"}))->capture_default_str()->group(group);
  r->add_option("--checkpoint", a.checkpoint, "Write the accumulated samples to FILE periodically")->group(group);
  r->add_option("--checkpoint-interval", a.checkpoint_interval, "Seconds between checkpoints")
      ->check(finite_number())->check(CLI::Range(0.0, 1e7))->capture_default_str()->group(group);
  r->add_flag("--resume", a.resume, "Continue from the --checkpoint file")->group(group);
}

std::uint64_t trace_memory(const Scene&, const RenderSettings& settings, const RenderArgs& args) {
  const std::uint64_t pixels = std::uint64_t(settings.width) * std::uint64_t(settings.height);
  // The sums and counts, the film made from them, its exposed copy and its encoding, and a
  // checkpoint's bytes.
  const std::uint64_t per_pixel = (sizeof(Rgb) + 4) + 3 * sizeof(Rgb) + (args.trace.checkpoint.empty() ? 0 : sizeof(Rgb) + 4);
  return pixels * per_pixel;
}

Rendered render_trace(const Scene& scene, const RenderSettings& settings, const RenderArgs& args,
                      const RenderOptions& common) {
  trace::TraceOptions options;
  static_cast<RenderOptions&>(options) = common;
  options.spp = settings.spp;
  options.time_limit = args.trace.time_limit;
  options.filter = filter_kind(args.trace.filter);
  options.sampler = args.trace.sampler == "independent" ? trace::SamplerKind::kIndependent : trace::SamplerKind::kSobol;
  options.integrator.kind = integrator_kind(args.renderer);
  options.integrator.max_depth = settings.max_depth;
  options.integrator.ambient = settings.ambient;
  options.integrator.light_samples = args.raster.light_samples;
  options.checkpoint = args.trace.checkpoint;
  options.checkpoint_interval = args.trace.checkpoint_interval;
  options.resume = args.trace.resume;
  trace::TraceReport report;
  Film film = trace::render(scene, options, &report);
  const double spp = double(report.samples) / (double(settings.width) * settings.height);
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s, %.4g spp, %.3g Msamples/s%s", args.renderer.c_str(), spp,
                double(report.samples) / report.seconds * 1e-6, report.interrupted ? ", interrupted" : "");
  if (report.discarded > 0)
    std::cerr << "radiant: warning: " << report.discarded << " samples were NaN, infinite or negative and counted as 0\n";
  Rendered out{std::move(film), buf};
  if (!report.checkpoint_error.empty()) out.failed_side_files.push_back("--checkpoint: " + report.checkpoint_error);
  return out;
}

}  // namespace radiant::app
