// Component tests of the loop's stages, one at a time (F Prime's style): each stage is built on
// its typed inputs, run, and its typed output checked, without the executive or a world.
#include "socnav/firmware/stages.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "fakes.hpp"
#include "socnav/firmware/operator_commands.hpp"
#include "socnav/firmware/people_stages.hpp"
#include "socnav/hal/sim/memory_command_link.hpp"

namespace socnav::firmware {
namespace {

using testing::FakeBase;
using testing::FakeClock;

class FakeLidar final : public hal::Lidar {
 public:
  hal::ReadResult read_latest(hal::LidarScan& out) override {
    if (!fresh) return hal::ReadResult::kNoNewData;
    out = *scan;
    fresh = false;
    return hal::ReadResult::kNew;
  }
  hal::DeviceHealth health() const override { return {hal::DeviceState::kOk}; }
  std::unique_ptr<hal::LidarScan> scan = std::make_unique<hal::LidarScan>();
  bool fresh = false;
};

class FakePeopleDetector final : public hal::PeopleDetector {
 public:
  hal::ReadResult read_latest(hal::DetectedPeople& out) override {
    if (!fresh) return hal::ReadResult::kNoNewData;
    out = people;
    fresh = false;
    return hal::ReadResult::kNew;
  }
  hal::DeviceHealth health() const override { return {hal::DeviceState::kOk}; }
  hal::DetectedPeople people;
  bool fresh = false;
};

struct Circle {
  double x, y, r;
};

// A UST-20LX scan (in the lidar's frame) of round legs in open space.
void scan_of(std::initializer_list<Circle> legs, hal::LidarScan& scan) {
  scan.beam_count = 1081;
  scan.angle_min_rad = static_cast<float>(-135.0 * std::numbers::pi / 180.0);
  scan.angle_increment_rad = static_cast<float>(0.25 * std::numbers::pi / 180.0);
  scan.range_min_m = 0.02f;
  scan.range_max_m = 20.0f;
  for (std::uint32_t i = 0; i < scan.beam_count; ++i) {
    const double a = scan.angle_rad(i);
    const double dx = std::cos(a), dy = std::sin(a);
    double best = hal::LidarScan::kNoReturn;
    for (const Circle& c : legs) {
      const double along = c.x * dx + c.y * dy;
      const double off2 = c.x * c.x + c.y * c.y - along * along;
      if (along <= 0 || off2 > c.r * c.r) continue;
      const double hit = along - std::sqrt(c.r * c.r - off2);
      if (best < 0 || hit < best) best = hit;
    }
    scan.ranges_m[i] = static_cast<float>(best);
  }
}

constexpr hal::TimeNs kPeriodNs = 100 * hal::kNsPerMs;
constexpr double kCell = 0.75;
constexpr double kLidarForward = 0.1675;

// The typed inputs and outputs the stages pass each other, on a 12 x 8 room of 0.75 m cells.
class StagesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<std::uint8_t> free_room(12 * 8, 0);
    ASSERT_TRUE(navigation_->set_map(12, 8, kCell, 0.0, 0.0, free_room));
    io_ = RobotIo{&lidar_, nullptr, &detector_, &base_, &clock_, &clock_, &link_};
    channel_.configure(&link_, CommandConfig{});
    supervisor_.reset(clock_.now_ns());
  }

  CycleContext next_cycle() {
    clock_.advance_us(kPeriodNs / hal::kNsPerUs);
    CycleContext ctx;
    ctx.cycle = ++cycle_;
    ctx.world_now_ns = clock_.now_ns();
    ctx.start_ns = clock_.now_ns();
    ctx.deadline_ns = clock_.now_ns() + kPeriodNs;
    ctx.timing_clock = &clock_;
    return ctx;
  }
  std::string reply() {
    hal::sim::MemoryCommandLink::Message m;
    return link_.take_reply(m) ? std::string(m.view()) : std::string("(none)");
  }

  FakeClock clock_;
  FakeLidar lidar_;
  FakePeopleDetector detector_;
  FakeBase base_;
  hal::sim::MemoryCommandLink link_;
  RobotIo io_;
  hal::EventLog events_;
  std::unique_ptr<SensorSnapshot> snapshot_ = std::make_unique<SensorSnapshot>();
  MapFrame frame_;
  CommandChannel channel_;
  Supervisor supervisor_{base_, events_};
  Executive executive_{clock_};
  std::unique_ptr<planner::Navigation> navigation_ = std::make_unique<planner::Navigation>();
  std::unique_ptr<perception::LaserPeople> people_ = std::make_unique<perception::LaserPeople>();
  MotionTarget target_;
  ControlStatus control_status_;
  TelemetryHistory history_;
  std::unique_ptr<planner::SocialPlanner> social_ = std::make_unique<planner::SocialPlanner>();
  TrackStage track_{*snapshot_, frame_, *people_};
  AwarenessStage awareness_{*snapshot_, frame_, *people_, track_};
  PlanStage plan_{*snapshot_, control_status_, *navigation_, target_,
                  events_,    *social_,        *people_,     awareness_};
  OperatorCommands commands_{*navigation_, supervisor_, frame_,
                             OperatorView{snapshot_.get(), &plan_, &control_status_, people_.get(),
                                          &awareness_, &executive_, &channel_, false}};
  std::uint64_t cycle_ = 0;
};

TEST_F(StagesTest, SenseCarriesOdometryIntoTheMapAndTheCameraPeopleIntoTheLidarsFrame) {
  SenseStage sense(io_, *snapshot_, frame_, channel_, commands_);
  sense.configure({{0.0, 0.0, 0.0}, {kLidarForward, 0.0, 0.0}, 500});
  sense.set_initial_pose({1.0, 2.0, std::numbers::pi / 2});
  lidar_.fresh = true;
  detector_.people.people.clear();
  ASSERT_TRUE(detector_.people.people.try_push_back({0.0, 2.0, 0.8}));
  detector_.fresh = true;

  CycleContext ctx = next_cycle();
  base_.odometry.stamp_ns = detector_.people.stamp_ns = ctx.world_now_ns;
  sense.run(ctx);
  EXPECT_TRUE(snapshot_->scan_is_new);
  EXPECT_EQ(frame_.source(), PoseSource::kConfiguration);
  EXPECT_NEAR(snapshot_->odometry.x_m, 1.0, 1e-12);
  EXPECT_NEAR(snapshot_->odometry.y_m, 2.0, 1e-12);
  ASSERT_TRUE(snapshot_->camera_people.valid);
  ASSERT_EQ(snapshot_->camera_people.people.size(), 1u);
  EXPECT_NEAR(snapshot_->camera_people.people[0].range_m, 2.0 - kLidarForward, 1e-6);
  EXPECT_NEAR(snapshot_->camera_people.people[0].bearing_rad, 0.0, 1e-6);
  EXPECT_FLOAT_EQ(snapshot_->camera_people.people[0].p_gaze, 0.8f);

  // A metre ahead by odometry is a metre north on the map, the robot facing north.
  ctx = next_cycle();
  base_.odometry.stamp_ns = ctx.world_now_ns;
  base_.odometry.x_m = 1.0;
  sense.run(ctx);
  EXPECT_FALSE(snapshot_->scan_is_new);
  EXPECT_NEAR(snapshot_->odometry.x_m, 1.0, 1e-12);
  EXPECT_NEAR(snapshot_->odometry.y_m, 3.0, 1e-12);
  EXPECT_TRUE(snapshot_->camera_people.valid);  // 100 ms old

  // No new people for longer than the camera's timeout: the laser works alone.
  for (int i = 0; i < 5; ++i) sense.run(next_cycle());
  EXPECT_FALSE(snapshot_->camera_people.valid);

  // set_pose over the channel moves the pose in the same cycle.
  const std::uint32_t version = frame_.version();
  ASSERT_TRUE(link_.post(R"({"cmd":"set_pose","x":5,"y":4,"yaw":0})"));
  ctx = next_cycle();
  base_.odometry.stamp_ns = ctx.world_now_ns;
  sense.run(ctx);
  EXPECT_EQ(reply().rfind("{\"ok\":true,\"cmd\":\"set_pose\"", 0), 0u);
  EXPECT_EQ(frame_.version(), version + 1);
  EXPECT_EQ(frame_.source(), PoseSource::kCommand);
  EXPECT_NEAR(snapshot_->odometry.x_m, 5.0, 1e-12);
  EXPECT_NEAR(snapshot_->odometry.y_m, 4.0, 1e-12);
  EXPECT_NEAR(snapshot_->odometry.yaw_rad, 0.0, 1e-12);
}

TEST_F(StagesTest, LegsAndTrackTurnScansIntoATrackInTheMapAndStartAfreshOnANewAnchor) {
  LegsStage legs(*snapshot_, *people_);
  track_.set_lidar_mount({kLidarForward, 0.0, 0.0});
  frame_.anchor({}, hal::Odometry{}, PoseSource::kConfiguration);
  scan_of({{2.0, 0.15, 0.06}, {2.0, -0.15, 0.06}}, snapshot_->scan);
  for (int i = 0; i < 5; ++i) {
    const CycleContext ctx = next_cycle();
    snapshot_->scan.stamp_ns = ctx.world_now_ns;
    snapshot_->scan_is_new = true;
    legs.run(ctx);
    track_.run(ctx);
  }
  ASSERT_EQ(people_->tracker().tracks().size(), 1u);
  const perception::Track& t = people_->tracker().tracks()[0];
  EXPECT_TRUE(t.confirmed);
  EXPECT_NEAR(t.state(0), 1.97 + kLidarForward, 0.06);  // the legs' fronts, from the base
  EXPECT_NEAR(t.state(1), 0.0, 0.03);

  frame_.anchor({3.0, 0.0, 0.0}, hal::Odometry{}, PoseSource::kCommand);
  snapshot_->scan_is_new = false;
  track_.run(next_cycle());
  EXPECT_EQ(people_->tracker().tracks().size(), 0u);
}

TEST_F(StagesTest, AwarenessTurnsPositiveAfterEpsilonOfEyeContactWithTheCamera) {
  LegsStage legs(*snapshot_, *people_);
  track_.set_lidar_mount({kLidarForward, 0.0, 0.0});
  awareness_.configure(perception::AwarenessConfig{}, 0.1);  // epsilon 5 s
  frame_.anchor({}, hal::Odometry{}, PoseSource::kConfiguration);
  scan_of({{2.0, 0.15, 0.06}, {2.0, -0.15, 0.06}}, snapshot_->scan);
  snapshot_->camera_people.people.clear();
  ASSERT_TRUE(snapshot_->camera_people.people.try_push_back({0.0f, 1.97f, 1.0f}));
  const auto run_for = [&](int cycles, bool camera) {
    snapshot_->camera_people.valid = camera;
    for (int i = 0; i < cycles; ++i) {
      const CycleContext ctx = next_cycle();
      snapshot_->scan.stamp_ns = ctx.world_now_ns;
      snapshot_->scan_is_new = true;
      legs.run(ctx);
      track_.run(ctx);
      awareness_.run(ctx);
    }
  };
  run_for(70, false);  // seen by the laser only: nothing known of their gaze
  ASSERT_EQ(people_->tracker().tracks().size(), 1u);
  const std::uint32_t id = people_->tracker().tracks()[0].id;
  EXPECT_EQ(awareness_.integrator().awareness(id), -1);
  run_for(45, true);  // 4.5 s of eye contact
  EXPECT_EQ(awareness_.integrator().awareness(id), -1);
  run_for(10, true);  // past 5 s
  EXPECT_EQ(awareness_.integrator().awareness(id), 1);
}

TEST_F(StagesTest, PlanPlansANewGoalAndAsksControlToFollowThisCycleOnly) {
  plan_.configure(false, 5 * hal::kNsPerMs, 60 * hal::kNsPerMs);
  snapshot_->odometry.x_m = 1.5 * kCell;
  snapshot_->odometry.y_m = 4.5 * kCell;
  CycleContext ctx = next_cycle();
  plan_.run(ctx);
  EXPECT_EQ(target_.mode, MotionMode::kHold);  // no goal
  ASSERT_TRUE(navigation_->set_goal(10.5 * kCell, 4.5 * kCell));
  ctx = next_cycle();
  plan_.run(ctx);
  EXPECT_EQ(navigation_->state(), planner::NavigationState::kFollowing);
  EXPECT_EQ(target_.mode, MotionMode::kFollowPath);
  EXPECT_EQ(target_.cycle, ctx.cycle);
  EXPECT_TRUE(target_.written);
  navigation_->cancel();
  plan_.run(next_cycle());
  EXPECT_EQ(target_.mode, MotionMode::kHold);
}

TEST_F(StagesTest, ControlFollowsOnlyAllowedFreshTargetsAndReportsWhatItDid) {
  ControlStage control(io_, *snapshot_, target_, *navigation_, supervisor_, control_status_);
  ASSERT_TRUE(navigation_->set_goal(10.5 * kCell, 4.5 * kCell));
  ASSERT_TRUE(navigation_->plan(1.5 * kCell, 4.5 * kCell));
  snapshot_->odometry.x_m = 1.5 * kCell;
  snapshot_->odometry.y_m = 4.5 * kCell;
  snapshot_->status.lidar.state = snapshot_->status.base.state = hal::DeviceState::kOk;
  const auto fresh_sensors = [&](const CycleContext& ctx) {
    snapshot_->status.last_scan_ns = snapshot_->status.last_odometry_ns = ctx.world_now_ns;
  };
  CycleContext ctx = next_cycle();
  fresh_sensors(ctx);
  target_ = MotionTarget{MotionMode::kFollowPath, 1.0, 0.0, ctx.cycle, true};
  control.run(ctx);
  EXPECT_GT(base_.last.vx_mps, 0.0f);
  EXPECT_EQ(control_status_.command.vx_mps, base_.last.vx_mps);
  EXPECT_TRUE(control_status_.motion_allowed);
  EXPECT_EQ(control_status_.cycle, ctx.cycle);

  ctx = next_cycle();  // last cycle's target: the planner did not run
  fresh_sensors(ctx);
  control.run(ctx);
  EXPECT_TRUE(base_.last.is_stop());

  ctx = next_cycle();  // the lidar silent for a second: the supervisor stops the base
  snapshot_->status.last_odometry_ns = ctx.world_now_ns;
  snapshot_->status.last_scan_ns = ctx.world_now_ns - hal::kNsPerS;
  target_.cycle = ctx.cycle;
  control.run(ctx);
  EXPECT_TRUE(base_.last.is_stop());
  EXPECT_FALSE(control_status_.motion_allowed);
}

TEST_F(StagesTest, ControlsProtectiveFieldHoldsAGoAndSaysSo) {
  ControlStage control(io_, *snapshot_, target_, *navigation_, supervisor_, control_status_);
  ProtectiveFieldConfig field;
  field.enabled = true;
  control.set_protective_field(field, {kLidarForward, 0.0, 0.0});
  ASSERT_TRUE(navigation_->set_goal(10.5 * kCell, 4.5 * kCell));
  ASSERT_TRUE(navigation_->plan(1.5 * kCell, 4.5 * kCell));
  snapshot_->odometry.x_m = 1.5 * kCell;
  snapshot_->odometry.y_m = 4.5 * kCell;
  // Someone's leg 0.3 m ahead of the lidar, which the empty room's map does not explain.
  scan_of({{0.35, 0.0, 0.06}}, snapshot_->scan);
  snapshot_->status.lidar.state = snapshot_->status.base.state = hal::DeviceState::kOk;
  const CycleContext ctx = next_cycle();
  snapshot_->status.last_scan_ns = snapshot_->status.last_odometry_ns = ctx.world_now_ns;
  target_ = MotionTarget{MotionMode::kFollowPath, 1.0, 0.0, ctx.cycle, true};
  control.run(ctx);
  EXPECT_TRUE(control_status_.held_by_field);
  EXPECT_EQ(base_.last.vx_mps, 0.0f);
  EXPECT_EQ(control.protective_stops(), 1u);
}

TEST_F(StagesTest, ReportKeepsTheCyclesStateAndSendsTelemetryToWatchers) {
  ReportStage report(*snapshot_, control_status_, history_, channel_, commands_);
  CommandConfig command;
  command.telemetry_period_ms = 100;
  channel_.configure(&link_, command);
  ASSERT_TRUE(link_.post(R"({"cmd":"watch"})"));
  channel_.service(commands_, clock_.now_ns());
  EXPECT_NE(reply().find("\"cmd\":\"watch\""), std::string::npos);
  control_status_.command.vx_mps = 0.1f;
  control_status_.motion_allowed = true;
  snapshot_->odometry.x_m = 2.0;
  report.run(next_cycle());
  ASSERT_EQ(history_.size(), 1u);
  EXPECT_FLOAT_EQ(history_.newest().vx_cmd_mps, 0.1f);
  EXPECT_FLOAT_EQ(history_.newest().x_m, 2.0f);
  EXPECT_TRUE(history_.newest().motion_allowed);
  const std::string telemetry = reply();
  EXPECT_EQ(telemetry.rfind("{\"type\":\"telemetry\"", 0), 0u) << telemetry;
  EXPECT_NE(telemetry.find("\"command\":{\"vx\":0.1"), std::string::npos) << telemetry;
}

}  // namespace
}  // namespace socnav::firmware
