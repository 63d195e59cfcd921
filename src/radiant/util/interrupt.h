#pragma once
// Stopping long work from outside (docs/reliability.md).
//   - The first SIGINT or SIGTERM asks the work to stop: renders then write what they have
//     and the program exits with kInterruptedExitCode.
//   - SIGTERM never ends the program at once: `timeout` and service managers send it, often
//     twice (to the process and to its group); a forced end is SIGKILL's job.
//   - A second Ctrl-C (SIGINT) at least kRepeatSeconds after the first ends the program at
//     once, unless a file is being written (CriticalWrite): then the program ends as soon as
//     the write has finished, so no output is ever left half-written or behind a temporary.

namespace radiant {

// The exit status of a render that a signal stopped after it wrote what it had (128 + SIGINT,
// as shells report an interrupted command).
inline constexpr int kInterruptedExitCode = 130;
// Signals closer together than this count as one (one delivery to a process and its group).
inline constexpr double kRepeatSeconds = 0.25;

void install_interrupt_handlers();
bool interrupt_requested();
void request_interrupt();  // what the handler does on the first signal; also for tests
void clear_interrupt();

// While one exists, a forced end (the second Ctrl-C) waits until the last one is destroyed.
class CriticalWrite {
 public:
  CriticalWrite();
  ~CriticalWrite();
  CriticalWrite(const CriticalWrite&) = delete;
  CriticalWrite& operator=(const CriticalWrite&) = delete;
};

}  // namespace radiant
