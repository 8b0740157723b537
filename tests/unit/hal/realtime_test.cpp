#include "socnav/hal/realtime.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace socnav::hal {
namespace {

TEST(Realtime, RefusesAPriorityOutOfRangeWithoutChangingAnything) {
  for (int priority : {0, -1, 100}) {
    const Status status = enter_realtime(priority);
    ASSERT_FALSE(status.ok()) << priority;
    EXPECT_EQ(status.error().code, ErrorCode::kInvalidArgument);
    EXPECT_NE(std::strstr(status.error().message.c_str(), "1 to 99"), nullptr)
        << status.error().message.c_str();
  }
}

}  // namespace
}  // namespace socnav::hal
