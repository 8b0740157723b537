#include "batch_progress.hpp"

#include <unistd.h>

#include <cinttypes>

namespace socnav::app {

BatchProgress::BatchProgress(const char* program, std::uint64_t runs)
    : program_(program),
      runs_(runs),
      shown_(runs > 1 && isatty(fileno(stderr)) == 1),
      start_(std::chrono::steady_clock::now()) {}

void BatchProgress::update(std::uint64_t done) {
  if (!shown_) return;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double remaining_s =
      done > 0 ? elapsed_s / static_cast<double>(done) * static_cast<double>(runs_ - done) : 0.0;
  std::fprintf(stderr, "\r%s: run %" PRIu64 " of %" PRIu64 ", %.0f s elapsed, about %.0f s to go ",
               program_, done, runs_, elapsed_s, remaining_s);
  std::fflush(stderr);
  on_screen_ = true;
}

void BatchProgress::finish() {
  if (!on_screen_) return;
  on_screen_ = false;
  std::fputs("\r\033[K", stderr);  // back to the line's start, and erase it
  std::fflush(stderr);
}

}  // namespace socnav::app
