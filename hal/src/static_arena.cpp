#include "socnav/hal/static_arena.hpp"

namespace socnav::hal {

void* StaticArena::allocate(std::size_t bytes, std::size_t alignment) {
  if (sealed_ || alignment == 0 || (alignment & (alignment - 1)) != 0) {
    ++failed_requests_;
    return nullptr;
  }
  const auto base = reinterpret_cast<std::uintptr_t>(storage_.data());
  const std::uintptr_t aligned = (base + used_ + alignment - 1) & ~(std::uintptr_t{alignment} - 1);
  const std::size_t offset = aligned - base;
  if (offset > storage_.size() || bytes > storage_.size() - offset) {
    ++failed_requests_;
    return nullptr;
  }
  used_ = offset + bytes;
  return storage_.data() + offset;
}

}  // namespace socnav::hal
