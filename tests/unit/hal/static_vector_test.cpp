#include "socnav/hal/static_vector.hpp"

#include <gtest/gtest.h>

#include "socnav/hal/alloc_counter.hpp"

namespace socnav::hal {
namespace {

TEST(StaticVector, PushesUpToCapacityThenRefuses) {
  StaticVector<int, 3> v;
  EXPECT_TRUE(v.try_push_back(1));
  EXPECT_TRUE(v.try_push_back(2));
  EXPECT_TRUE(v.try_push_back(3));
  EXPECT_TRUE(v.full());
  EXPECT_FALSE(v.try_push_back(4));
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[2], 3);
}

TEST(StaticVector, SwapRemoveMovesTheLastElementIn) {
  StaticVector<int, 4> v;
  for (int i : {10, 20, 30, 40}) ASSERT_TRUE(v.try_push_back(i));
  v.swap_remove(1);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], 10);
  EXPECT_EQ(v[1], 40);
  EXPECT_EQ(v[2], 30);
  v.swap_remove(7);  // out of range: no change
  EXPECT_EQ(v.size(), 3u);
}

struct Counted {
  static inline int alive = 0;
  Counted() { ++alive; }
  Counted(const Counted&) { ++alive; }
  Counted& operator=(const Counted&) = default;
  ~Counted() { --alive; }
};

TEST(StaticVector, DestroysWhatItHolds) {
  {
    StaticVector<Counted, 4> v;
    ASSERT_TRUE(v.try_emplace_back());
    ASSERT_TRUE(v.try_emplace_back());
    StaticVector<Counted, 4> copy = v;
    EXPECT_EQ(Counted::alive, 4);
    copy.pop_back();
    EXPECT_EQ(Counted::alive, 3);
  }
  EXPECT_EQ(Counted::alive, 0);
}

TEST(StaticVector, NeverTouchesTheHeap) {
  alloc::Scope scope;
  StaticVector<double, 256> v;
  for (int i = 0; i < 300; ++i) (void)v.try_push_back(i);
  v.clear();
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
}  // namespace socnav::hal
