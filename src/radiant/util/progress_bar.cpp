#include "radiant/util/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <mutex>

namespace radiant {
namespace {
std::mutex g_draw_mutex;

std::string format_seconds(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.1fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) / 60) % 60);
  return buf;
}
}  // namespace

ProgressBar::ProgressBar(std::string label, double total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled && stderr_is_terminal()),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

ProgressBar::~ProgressBar() { finish(); }

bool ProgressBar::stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void ProgressBar::update(double done) {
  if (!enabled_) return;
  std::lock_guard lock(g_draw_mutex);
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(done);
}

void ProgressBar::draw(double done) {
  const double fraction = total_ > 0 ? std::clamp(done / total_, 0.0, 1.0) : 1.0;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int width = 30, filled = int(fraction * width);
  std::string bar(std::size_t(filled), '#');
  bar.resize(width, '.');
  const std::string eta = fraction > 0 ? format_seconds(elapsed / fraction - elapsed) : "?";
  std::fprintf(stderr, "\r%s [%s] %5.1f%%  %s elapsed, ETA %s  ", label_.c_str(), bar.c_str(), 100 * fraction,
               format_seconds(elapsed).c_str(), eta.c_str());
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  std::lock_guard lock(g_draw_mutex);
  std::fprintf(stderr, "\r\033[K");  // clear the line; the caller prints the summary
  std::fflush(stderr);
}

}  // namespace radiant
