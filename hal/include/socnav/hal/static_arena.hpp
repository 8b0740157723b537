#pragma once
// One block of static storage that initialisation carves buffers from. After init the arena is
// sealed: a late request fails (returns nullptr) and is counted, so a stage that tries to grow
// shows up in the report instead of reaching for the heap.
#include <cstddef>
#include <cstdint>
#include <new>
#include <span>
#include <type_traits>
#include <utility>

namespace socnav::hal {

class StaticArena {
 public:
  StaticArena(std::span<std::byte> storage) : storage_(storage) {}  // NOLINT
  StaticArena(const StaticArena&) = delete;
  StaticArena& operator=(const StaticArena&) = delete;

  // Raw bytes, aligned; nullptr when the arena is full or sealed.
  void* allocate(std::size_t bytes, std::size_t alignment);

  // An array of `count` value-initialised T; an empty span when it does not fit.
  template <typename T>
  std::span<T> allocate_array(std::size_t count) {
    static_assert(std::is_trivially_destructible_v<T>, "arena memory is never destroyed");
    void* p = allocate(sizeof(T) * count, alignof(T));
    if (p == nullptr) return {};
    T* first = static_cast<T*>(p);
    for (std::size_t i = 0; i < count; ++i) ::new (static_cast<void*>(first + i)) T();
    return {first, count};
  }

  template <typename T, typename... Args>
  T* create(Args&&... args) {
    static_assert(std::is_trivially_destructible_v<T>, "arena memory is never destroyed");
    void* p = allocate(sizeof(T), alignof(T));
    return p == nullptr ? nullptr : ::new (p) T(std::forward<Args>(args)...);
  }

  void seal() { sealed_ = true; }
  bool sealed() const { return sealed_; }
  std::size_t used_bytes() const { return used_; }
  std::size_t capacity_bytes() const { return storage_.size(); }
  std::uint32_t failed_requests() const { return failed_requests_; }

 private:
  std::span<std::byte> storage_;
  std::size_t used_ = 0;
  std::uint32_t failed_requests_ = 0;
  bool sealed_ = false;
};

}  // namespace socnav::hal
