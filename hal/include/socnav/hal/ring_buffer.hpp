#pragma once
// A fixed-capacity ring of values. When full, push overwrites the oldest element and says so: the
// right behaviour for logs and sample histories, where the newest data matters most.
#include <array>
#include <cstddef>

namespace socnav::hal {

template <typename T, std::size_t Capacity>
class RingBuffer {
  static_assert(Capacity > 0, "a RingBuffer needs room for one element");

 public:
  static constexpr std::size_t capacity() { return Capacity; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == Capacity; }
  // Elements overwritten because the ring was full.
  std::size_t overwritten() const { return overwritten_; }

  // Returns false when the oldest element had to be overwritten.
  bool push(const T& value) {
    items_[(head_ + size_) % Capacity] = value;
    if (size_ < Capacity) {
      ++size_;
      return true;
    }
    head_ = (head_ + 1) % Capacity;
    ++overwritten_;
    return false;
  }

  // Removes the oldest element into `out`; false when empty.
  bool pop(T& out) {
    if (size_ == 0) return false;
    out = items_[head_];
    head_ = (head_ + 1) % Capacity;
    --size_;
    return true;
  }

  // i = 0 is the oldest element.
  const T& operator[](std::size_t i) const { return items_[(head_ + i) % Capacity]; }
  T& operator[](std::size_t i) { return items_[(head_ + i) % Capacity]; }
  const T& newest() const { return (*this)[size_ - 1]; }

  void clear() {
    head_ = 0;
    size_ = 0;
  }

 private:
  std::array<T, Capacity> items_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::size_t overwritten_ = 0;
};

}  // namespace socnav::hal
