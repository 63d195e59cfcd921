#include "radiant/util/interrupt.h"

#include <time.h>

#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstdlib>

namespace radiant {
namespace {

// Everything the handler touches is a lock-free atomic, and clock_gettime is
// async-signal-safe (POSIX.1-2008), so the handler may run at any point of the program.
std::atomic<int> g_requests{0};
std::atomic<std::int64_t> g_first_ns{0};  // when the first signal came
std::atomic<int> g_critical{0};           // CriticalWrite guards alive
std::atomic<bool> g_exit_pending{false};  // a forced end waits for the guards
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<std::int64_t>::is_always_lock_free &&
                  std::atomic<bool>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

std::int64_t now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return std::int64_t(t.tv_sec) * 1000000000 + t.tv_nsec;
}

void on_signal(int signal) {
  const std::int64_t now = now_ns();
  if (g_requests.fetch_add(1) == 0) {
    g_first_ns.store(now);
    return;
  }
  if (signal != SIGINT) return;
  if (double(now - g_first_ns.load()) < kRepeatSeconds * 1e9) return;  // the same request
  if (g_critical.load() > 0) {
    g_exit_pending.store(true);
    return;
  }
  std::_Exit(kInterruptedExitCode);
}

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupt_requested() { return g_requests.load(std::memory_order_relaxed) > 0; }
void request_interrupt() {
  g_first_ns.store(now_ns());
  g_requests.store(1);
}
void clear_interrupt() {
  g_requests.store(0);
  g_exit_pending.store(false);
}

CriticalWrite::CriticalWrite() { g_critical.fetch_add(1); }

CriticalWrite::~CriticalWrite() {
  if (g_critical.fetch_sub(1) == 1 && g_exit_pending.load()) std::_Exit(kInterruptedExitCode);
}

}  // namespace radiant
