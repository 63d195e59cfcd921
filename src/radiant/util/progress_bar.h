#pragma once
// A progress bar with elapsed time and ETA on stderr when stderr is a terminal; silent
// otherwise (the caller prints a one-line summary instead).

#include <chrono>
#include <string>

namespace radiant {

class ProgressBar {
 public:
  ProgressBar(std::string label, double total, bool enabled);
  ~ProgressBar();
  // Thread-safe; redraws at most every 100 ms.
  void update(double done);
  void finish();
  static bool stderr_is_terminal();

 private:
  void draw(double done);
  std::string label_;
  double total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace radiant
