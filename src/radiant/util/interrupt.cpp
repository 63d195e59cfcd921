#include "radiant/util/interrupt.h"

#include <atomic>
#include <csignal>
#include <cstdlib>

namespace radiant {
namespace {

std::atomic<int> g_requests{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

void on_signal(int) {
  if (g_requests.fetch_add(1) >= 1) std::_Exit(130);
}

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupt_requested() { return g_requests.load(std::memory_order_relaxed) > 0; }
void request_interrupt() { g_requests.store(1); }
void clear_interrupt() { g_requests.store(0); }

}  // namespace radiant
