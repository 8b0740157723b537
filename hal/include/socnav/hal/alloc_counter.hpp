#pragma once
// Counts heap allocations made by the calling thread. The hooks are a replaced global operator new
// (all builds) and, on glibc builds without a sanitizer, replaced malloc / calloc / realloc /
// aligned allocation, so that C code and Eigen's aligned_malloc are counted too. Linking
// socnav::hal installs them.
#include <cstdint>

namespace socnav::hal::alloc {

struct Counts {
  std::uint64_t allocations = 0;
  std::uint64_t bytes = 0;
};

// Allocations by this thread since it started.
Counts thread_counts();

// True when malloc itself is counted (false under ASan/TSan, whose allocator must stay theirs:
// there only operator new is counted).
bool counts_malloc();

// Counts the allocations between construction and `allocations()`.
class Scope {
 public:
  Scope() : start_(thread_counts()) {}
  std::uint64_t allocations() const { return thread_counts().allocations - start_.allocations; }
  std::uint64_t bytes() const { return thread_counts().bytes - start_.bytes; }

 private:
  Counts start_;
};

}  // namespace socnav::hal::alloc
