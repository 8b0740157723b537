#include "socnav/hal/event_log.hpp"

#include <gtest/gtest.h>

#include "socnav/hal/alloc_counter.hpp"

namespace socnav::hal {
namespace {

TEST(EventLog, ThrottlesRepeatsOfTheSameEvent) {
  EventLog log(kNsPerS);
  EXPECT_TRUE(log.record(0, Severity::kWarning, 1, "lidar stale %d", 1));
  EXPECT_FALSE(log.record(100 * kNsPerMs, Severity::kWarning, 1, "lidar stale %d", 2));
  EXPECT_FALSE(log.record(200 * kNsPerMs, Severity::kWarning, 1, "lidar stale %d", 3));
  EXPECT_TRUE(log.record(50 * kNsPerMs, Severity::kInfo, 2, "other"));
  EXPECT_TRUE(log.record(1500 * kNsPerMs, Severity::kWarning, 1, "lidar stale %d", 4));
  ASSERT_EQ(log.events().size(), 3u);
  EXPECT_EQ(log.events()[0].repeats, 2u);
  EXPECT_STREQ(log.events()[0].text.c_str(), "lidar stale 1");
  EXPECT_STREQ(log.events()[2].text.c_str(), "lidar stale 4");
  EXPECT_EQ(log.total(), 5u);
}

TEST(EventLog, KeepsTheNewestWhenFullWithoutTheHeap) {
  EventLog log(0);
  alloc::Scope scope;
  for (int i = 0; i < 1000; ++i) {
    (void)log.record(i, Severity::kInfo, static_cast<std::uint16_t>(i % 50), "event %d", i);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  ASSERT_EQ(log.events().size(), EventLog::kCapacity);
  EXPECT_STREQ(log.events().newest().text.c_str(), "event 999");
}

}  // namespace
}  // namespace socnav::hal
