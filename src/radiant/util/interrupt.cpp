#include "radiant/util/interrupt.h"

#include <time.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <exception>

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

// One line on stderr by write(2), the only way a handler may print.
void say(const char* line) {
  std::size_t n = 0;
  while (line[n]) ++n;
  [[maybe_unused]] const auto written = ::write(2, line, n);
}

constexpr const char* kForcedEnd = "radiant: stopped at once by a second Ctrl-C: the image was not written\n";

void on_signal(int signal) {
  const std::int64_t now = now_ns();
  std::int64_t unset = 0;
  g_first_ns.compare_exchange_strong(unset, now);  // before the count, so a second handler sees it
  if (g_requests.fetch_add(1) == 0) return;
  if (signal != SIGINT) return;
  if (double(now - g_first_ns.load()) < kRepeatSeconds * 1e9) return;  // the same request
  // The pending flag goes up before the guard count is read, so a guard that ends meanwhile
  // sees it (its destructor lowers the count, then reads the flag).
  g_exit_pending.store(true);
  if (g_critical.load() > 0) return;
  say(kForcedEnd);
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
  g_first_ns.store(0);
  g_exit_pending.store(false);
}

CriticalWrite::CriticalWrite() { g_critical.fetch_add(1); }

CriticalWrite::~CriticalWrite() {
  // A write that failed is leaving by an exception: its error must still be said, so the
  // forced end waits for the command to report it (it then exits 1).
  if (g_critical.fetch_sub(1) == 1 && g_exit_pending.load() && std::uncaught_exceptions() == 0) {
    say("radiant: stopped by a second Ctrl-C after finishing the file being written\n");
    std::_Exit(kInterruptedExitCode);
  }
}

}  // namespace radiant
