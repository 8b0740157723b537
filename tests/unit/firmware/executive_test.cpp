#include "socnav/firmware/executive.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "fakes.hpp"
#include "socnav/firmware/supervisor.hpp"
#include "socnav/hal/event_log.hpp"

namespace socnav::firmware {
namespace {

using testing::FakeBase;
using testing::FakeClock;

// A stage that takes a set time on the fake clock and remembers the time it was offered.
class TimedStage final : public StageHook {
 public:
  TimedStage(FakeClock& clock, std::int64_t takes_us) : clock_(clock), takes_us_(takes_us) {}
  void run(const CycleContext& ctx) override {
    offered_us.push_back(ctx.time_available_us());
    clock_.advance_us(takes_us_);
  }
  void set_takes_us(std::int64_t us) { takes_us_ = us; }
  std::vector<std::int64_t> offered_us;

 private:
  FakeClock& clock_;
  std::int64_t takes_us_;
};

class ExecutiveTest : public ::testing::Test {
 protected:
  ExecutiveTest() { exec_.configure(kX86StageTable, 100'000); }
  FakeClock clock_;
  Executive exec_{clock_};
};

TEST_F(ExecutiveTest, CountsAnOverrunningStage) {
  TimedStage sense(clock_, 500);     // budget 2000 us
  TimedStage control(clock_, 1500);  // budget 1000 us: overruns
  exec_.attach(StageId::kSense, sense);
  exec_.attach(StageId::kControl, control);
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(exec_.run_cycle(0));

  const StageStats& s = exec_.stage_stats(StageId::kSense);
  const StageStats& c = exec_.stage_stats(StageId::kControl);
  EXPECT_EQ(s.count(), 10u);
  EXPECT_EQ(s.overruns(), 0u);
  EXPECT_EQ(s.max_us(), 500u);
  EXPECT_EQ(c.overruns(), 10u);
  EXPECT_DOUBLE_EQ(c.mean_us(), 1500.0);
  EXPECT_EQ(c.p50_us(), 1500u);  // within the histogram's 3 %, clamped to the max seen
  EXPECT_EQ(exec_.loop_stats().cycles, 10u);
  EXPECT_EQ(exec_.loop_stats().deadline_misses, 0u);
  EXPECT_EQ(exec_.loop_stats().cycle.max_us(), 2000u);
  EXPECT_EQ(exec_.stage_stats(StageId::kPlan).count(), 0u);  // not attached
}

TEST_F(ExecutiveTest, TellsTheAnytimeStageWhatIsLeft) {
  TimedStage sense(clock_, 30'000);
  TimedStage plan(clock_, 10'000);
  exec_.attach(StageId::kSense, sense);
  exec_.attach(StageId::kPlan, plan);
  exec_.run_cycle(0);
  ASSERT_EQ(plan.offered_us.size(), 1u);
  EXPECT_EQ(plan.offered_us[0], 70'000);
}

TEST_F(ExecutiveTest, SkipsASkippableStageWithoutRoomAndCountsIt) {
  TimedStage sense(clock_, 90'000);
  TimedStage persons(clock_, 1'000);  // budget 15000 us: only 10000 left
  TimedStage control(clock_, 100);    // essential: runs anyway
  exec_.attach(StageId::kSense, sense);
  exec_.attach(StageId::kPersons, persons);
  exec_.attach(StageId::kControl, control);
  exec_.run_cycle(0);
  EXPECT_EQ(exec_.stage_stats(StageId::kPersons).count(), 0u);
  EXPECT_EQ(exec_.stage_stats(StageId::kPersons).skips(), 1u);
  EXPECT_EQ(exec_.stage_stats(StageId::kControl).count(), 1u);
}

TEST_F(ExecutiveTest, RunsALowRateStageEveryNthCycle) {
  StageTable table = kX86StageTable;
  table[index_of(StageId::kPersons)].rate_divisor = 3;
  exec_.configure(table, 100'000);
  TimedStage persons(clock_, 10);
  exec_.attach(StageId::kPersons, persons);
  for (int i = 0; i < 9; ++i) exec_.run_cycle(0);
  EXPECT_EQ(exec_.stage_stats(StageId::kPersons).count(), 3u);
}

TEST_F(ExecutiveTest, AMissedDeadlineStopsTheBaseAtOnce) {
  FakeBase base;
  hal::EventLog events;
  Supervisor supervisor(base, events);
  supervisor.reset(0);
  exec_.set_deadline_handler(supervisor);
  TimedStage sense(clock_, 1'000);
  TimedStage plan(clock_, 20'000);
  exec_.attach(StageId::kSense, sense);
  exec_.attach(StageId::kPlan, plan);
  EXPECT_TRUE(exec_.run_cycle(0));
  EXPECT_EQ(base.stops, 0);

  plan.set_takes_us(120'000);  // the planner runs away
  EXPECT_FALSE(exec_.run_cycle(0));
  EXPECT_EQ(exec_.loop_stats().deadline_misses, 1u);
  EXPECT_EQ(exec_.stage_stats(StageId::kPlan).overruns(), 1u);
  EXPECT_EQ(base.stops, 1);
  EXPECT_TRUE(base.last.is_stop());
  EXPECT_FALSE(supervisor.motion_allowed());
  EXPECT_TRUE(supervisor.active(StopReason::kDeadlineMiss));
  ASSERT_GE(events.events().size(), 1u);
  EXPECT_NE(events.events().newest().text.view().find("deadline-miss"), std::string_view::npos);
}

TEST_F(ExecutiveTest, MeasuresStartJitterAndSlipsOnlyWhenPaced) {
  TimedStage sense(clock_, 100);
  exec_.attach(StageId::kSense, sense);
  exec_.run_cycle(0);  // not paced
  EXPECT_EQ(exec_.loop_stats().start_jitter.count(), 0u);
  const hal::TimeNs now = clock_.now_ns();
  exec_.run_cycle(0, now - 250 * hal::kNsPerUs);  // started 250 us late
  EXPECT_EQ(exec_.loop_stats().start_jitter.max_us(), 250u);
  EXPECT_EQ(exec_.loop_stats().slips, 0u);
  exec_.run_cycle(0, clock_.now_ns() - 150'000 * hal::kNsPerUs);  // 1.5 periods late
  EXPECT_EQ(exec_.loop_stats().slips, 1u);
}

}  // namespace
}  // namespace socnav::firmware
