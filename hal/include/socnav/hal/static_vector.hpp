#pragma once
// A vector with its storage inline and a capacity fixed at compile time. Overflow is a result the
// caller handles (try_push_back returns false), never a heap allocation or undefined behaviour.
#include <cstddef>
#include <new>
#include <span>
#include <type_traits>
#include <utility>

namespace socnav::hal {

template <typename T, std::size_t Capacity>
class StaticVector {
  static_assert(Capacity > 0, "a StaticVector needs room for one element");

 public:
  using value_type = T;
  using size_type = std::size_t;
  using iterator = T*;
  using const_iterator = const T*;

  StaticVector() = default;
  StaticVector(const StaticVector& other) { copy_from(other); }
  StaticVector& operator=(const StaticVector& other) {
    if (this != &other) {
      clear();
      copy_from(other);
    }
    return *this;
  }
  ~StaticVector() { clear(); }

  static constexpr size_type capacity() { return Capacity; }
  size_type size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == Capacity; }

  // Returns false (and leaves the vector unchanged) when full.
  template <typename... Args>
  bool try_emplace_back(Args&&... args) {
    if (full()) return false;
    ::new (static_cast<void*>(slot(size_))) T(std::forward<Args>(args)...);
    ++size_;
    return true;
  }
  bool try_push_back(const T& value) { return try_emplace_back(value); }

  void pop_back() {
    if (size_ == 0) return;
    --size_;
    std::destroy_at(data() + size_);
  }

  // Removes element `index` by moving the last one into its place (order is not kept).
  void swap_remove(size_type index) {
    if (index >= size_) return;
    if (index != size_ - 1) data()[index] = std::move(data()[size_ - 1]);
    pop_back();
  }

  void clear() {
    if constexpr (!std::is_trivially_destructible_v<T>) {
      for (size_type i = 0; i < size_; ++i) std::destroy_at(data() + i);
    }
    size_ = 0;
  }

  // storage_ is aligned for T; going through void* says so to the compiler.
  T* data() { return std::launder(static_cast<T*>(static_cast<void*>(storage_))); }
  const T* data() const {
    return std::launder(static_cast<const T*>(static_cast<const void*>(storage_)));
  }
  // Unchecked, as std::vector's; callers index below size().
  T& operator[](size_type i) { return data()[i]; }
  const T& operator[](size_type i) const { return data()[i]; }
  T& back() { return data()[size_ - 1]; }
  const T& back() const { return data()[size_ - 1]; }

  iterator begin() { return data(); }
  iterator end() { return data() + size_; }
  const_iterator begin() const { return data(); }
  const_iterator end() const { return data() + size_; }
  std::span<T> span() { return {data(), size_}; }
  std::span<const T> span() const { return {data(), size_}; }

 private:
  void* slot(size_type i) { return storage_ + i * sizeof(T); }
  void copy_from(const StaticVector& other) {
    for (const T& v : other) (void)try_push_back(v);
  }

  alignas(T) unsigned char storage_[Capacity * sizeof(T)];
  size_type size_ = 0;
};

}  // namespace socnav::hal
