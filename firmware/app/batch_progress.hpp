#pragma once
// A batch's progress line for the person at the terminal: run k of N, the time spent, and the
// time still to go at the pace so far, rewritten in place on stderr. Nothing at all when stderr is
// not a terminal (a pipe, a file, CI), so that logs and captured output stay as they were.
#include <chrono>
#include <cstdint>
#include <cstdio>

namespace socnav::app {

class BatchProgress {
 public:
  BatchProgress(const char* program, std::uint64_t runs);
  // After run `done` (1-based) of the batch.
  void update(std::uint64_t done);
  // Clears the line (before the summary is printed).
  void finish();
  bool shown() const { return shown_; }

 private:
  const char* program_;
  std::uint64_t runs_;
  bool shown_;
  bool on_screen_ = false;  // a line is showing, to be cleared
  std::chrono::steady_clock::time_point start_;
};

}  // namespace socnav::app
