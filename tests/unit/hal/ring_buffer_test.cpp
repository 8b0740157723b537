#include "socnav/hal/ring_buffer.hpp"

#include <gtest/gtest.h>

namespace socnav::hal {
namespace {

TEST(RingBuffer, KeepsOrderAndOverwritesTheOldestWhenFull) {
  RingBuffer<int, 3> ring;
  EXPECT_TRUE(ring.push(1));
  EXPECT_TRUE(ring.push(2));
  EXPECT_TRUE(ring.push(3));
  EXPECT_FALSE(ring.push(4));  // 1 is gone
  EXPECT_EQ(ring.overwritten(), 1u);
  ASSERT_EQ(ring.size(), 3u);
  EXPECT_EQ(ring[0], 2);
  EXPECT_EQ(ring.newest(), 4);
  int out = 0;
  ASSERT_TRUE(ring.pop(out));
  EXPECT_EQ(out, 2);
  ASSERT_TRUE(ring.pop(out));
  ASSERT_TRUE(ring.pop(out));
  EXPECT_EQ(out, 4);
  EXPECT_FALSE(ring.pop(out));
}

TEST(RingBuffer, WrapsManyTimes) {
  RingBuffer<int, 5> ring;
  for (int i = 0; i < 1000; ++i) (void)ring.push(i);
  ASSERT_EQ(ring.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(ring[k], 995 + static_cast<int>(k));
}

}  // namespace
}  // namespace socnav::hal
