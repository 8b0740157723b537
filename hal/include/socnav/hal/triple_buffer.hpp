#pragma once
// Hands the newest of a stream of values from one thread to another without either waiting: the
// writer fills back() and publish()es it; the reader take()s the newest published value, if it
// has not taken it already, and reads it at front(). A value published before the reader took
// the one before is superseded (the reader only ever wants the latest). The three slots are
// inline, so a large T makes a large object: give it static storage or make it at start-up.
// One writer thread and one reader thread; both may be the same thread.
#include <array>
#include <atomic>
#include <cstdint>

namespace socnav::hal {

template <typename T>
class TripleBuffer {
 public:
  // The writer's slot: fill it, then publish().
  T& back() { return slots_[back_]; }
  // Makes back() the newest value. Release: a reader that takes it sees all of it.
  void publish() {
    const std::uint8_t old = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel);
    if ((old & kFresh) != 0) superseded_.fetch_add(1, std::memory_order_relaxed);
    back_ = static_cast<std::uint8_t>(old & kIndex);
  }
  // True, with the newest value at front(), when one was published since the last take().
  bool take() {
    if ((middle_.load(std::memory_order_acquire) & kFresh) == 0) return false;
    front_ =
        static_cast<std::uint8_t>(middle_.exchange(front_, std::memory_order_acq_rel) & kIndex);
    return true;
  }
  // The reader's slot: the value the last successful take() returned.
  const T& front() const { return slots_[front_]; }
  // Values published and replaced before anyone took them.
  std::uint64_t superseded() const { return superseded_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::uint8_t kIndex = 3;
  static constexpr std::uint8_t kFresh = 4;  // in middle_: the slot there is untaken

  std::array<T, 3> slots_{};
  std::uint8_t back_ = 0;
  std::atomic<std::uint8_t> middle_{1};
  std::uint8_t front_ = 2;
  std::atomic<std::uint64_t> superseded_{0};
};

}  // namespace socnav::hal
