#include "socnav/hal/triple_buffer.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace socnav::hal {
namespace {

TEST(TripleBuffer, GivesTheNewestValueOnceAndCountsWhatWasSuperseded) {
  TripleBuffer<int> buffer;
  EXPECT_FALSE(buffer.take());  // nothing published yet
  buffer.back() = 1;
  buffer.publish();
  buffer.back() = 2;
  buffer.publish();  // 1 was never taken
  ASSERT_TRUE(buffer.take());
  EXPECT_EQ(buffer.front(), 2);
  EXPECT_FALSE(buffer.take());  // taken already
  EXPECT_EQ(buffer.front(), 2);
  buffer.back() = 3;
  buffer.publish();
  ASSERT_TRUE(buffer.take());
  EXPECT_EQ(buffer.front(), 3);
  EXPECT_EQ(buffer.superseded(), 1u);
}

// A writer and a reader on two threads: the reader sees whole values, newer each time, and the
// last one the writer published.
TEST(TripleBuffer, HandsWholeValuesFromOneThreadToAnother) {
  struct Pair {
    int a = 0;
    int b = 0;
  };
  TripleBuffer<Pair> buffer;
  constexpr int kValues = 20000;
  std::thread writer([&] {
    for (int i = 1; i <= kValues; ++i) {
      buffer.back() = {i, -i};
      buffer.publish();
    }
  });
  int last = 0;
  bool torn = false, backwards = false;
  while (last < kValues) {
    if (!buffer.take()) continue;
    const Pair p = buffer.front();
    torn = torn || p.b != -p.a;
    backwards = backwards || p.a <= last;
    last = p.a;
  }
  writer.join();
  EXPECT_FALSE(torn);
  EXPECT_FALSE(backwards);
  EXPECT_EQ(last, kValues);
}

}  // namespace
}  // namespace socnav::hal
