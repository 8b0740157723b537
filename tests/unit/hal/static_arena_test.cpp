#include "socnav/hal/static_arena.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace socnav::hal {
namespace {

TEST(StaticArena, AlignsAndRunsOutCleanly) {
  alignas(64) static std::byte storage[256];
  StaticArena arena(storage);
  auto bytes = arena.allocate_array<std::uint8_t>(3);
  ASSERT_EQ(bytes.size(), 3u);
  auto doubles = arena.allocate_array<double>(4);
  ASSERT_EQ(doubles.size(), 4u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(doubles.data()) % alignof(double), 0u);
  EXPECT_EQ(doubles[3], 0.0);                              // value-initialised
  EXPECT_TRUE(arena.allocate_array<double>(100).empty());  // does not fit
  EXPECT_EQ(arena.failed_requests(), 1u);
  EXPECT_LE(arena.used_bytes(), arena.capacity_bytes());
}

TEST(StaticArena, RefusesEverythingOnceSealed) {
  alignas(16) static std::byte storage[128];
  StaticArena arena(storage);
  ASSERT_NE(arena.create<int>(7), nullptr);
  arena.seal();
  EXPECT_EQ(arena.create<int>(8), nullptr);
  EXPECT_EQ(arena.failed_requests(), 1u);
}

TEST(StaticArena, RejectsAnAlignmentThatIsNotAPowerOfTwo) {
  alignas(16) static std::byte storage[64];
  StaticArena arena(storage);
  EXPECT_EQ(arena.allocate(8, 3), nullptr);
}

}  // namespace
}  // namespace socnav::hal
