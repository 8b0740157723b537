#include "socnav/firmware/dry_run_base.hpp"

#include <gtest/gtest.h>

#include "fakes.hpp"

namespace socnav::firmware {
namespace {

TEST(DryRunBase, TakesEveryCommandLogsEachChangeAndStaysPut) {
  testing::FakeClock clock;
  DryRunBase base(clock);
  hal::VelocityCommand go{0.2f, 0.0f, 0.1f, 1};
  EXPECT_EQ(base.command(hal::VelocityCommand::stop(0)), hal::CommandResult::kSent);
  EXPECT_EQ(base.command(go), hal::CommandResult::kSent);
  EXPECT_EQ(base.command(go), hal::CommandResult::kSent);  // the same: not logged again
  EXPECT_EQ(base.stop(5), hal::CommandResult::kSent);
  hal::VelocityCommand logged;
  ASSERT_TRUE(base.take_logged(logged));
  EXPECT_TRUE(logged.is_stop());
  ASSERT_TRUE(base.take_logged(logged));
  EXPECT_FLOAT_EQ(logged.vx_mps, 0.2f);
  ASSERT_TRUE(base.take_logged(logged));
  EXPECT_TRUE(logged.is_stop());
  EXPECT_FALSE(base.take_logged(logged));
  EXPECT_EQ(base.commands(), 4u);
  EXPECT_EQ(base.moving_commands(), 2u);
  EXPECT_EQ(base.stops(), 1u);

  hal::Odometry odometry;
  clock.advance_us(250);
  ASSERT_EQ(base.read_odometry(odometry), hal::ReadResult::kNew);
  EXPECT_EQ(odometry.stamp_ns, clock.now_ns());  // fresh: the supervisor lets the loop run
  EXPECT_EQ(odometry.x_m, 0.0);                  // and nothing moved
  EXPECT_TRUE(base.health().ok());
}

}  // namespace
}  // namespace socnav::firmware
