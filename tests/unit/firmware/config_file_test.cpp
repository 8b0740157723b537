#include "socnav/firmware/config_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "socnav/firmware/config_schema.hpp"

namespace socnav::firmware {
namespace {

std::string message_of(const char* yaml) {
  auto result = load_config_text(yaml, "robot.yaml");
  EXPECT_FALSE(result) << "accepted: " << yaml;
  return result ? std::string() : std::string(result.error().message.view());
}

TEST(ConfigFile, AnEmptyFileGivesTheDefaults) {
  auto result = load_config_text("# nothing set\n", "empty.yaml");
  ASSERT_TRUE(result) << result.error().message.c_str();
  EXPECT_EQ(result.value().loop.period_us, 100'000u);
  EXPECT_DOUBLE_EQ(result.value().robot.max_speed_mps, 0.22);
  EXPECT_EQ(result.value().devices.lidar_port, 10940u);
}

TEST(ConfigFile, ReadsEveryKindOfField) {
  auto result = load_config_text(
      "loop:\n  period_us: 95000\n"
      "stages:\n  plan:\n    budget_us: 20000\n  persons:\n    rate_divisor: 3\n"
      "supervisor:\n  camera_required: true\n"
      "robot:\n  max_speed_mps: 0.3\n"
      "devices:\n  lidar:\n    driver: sim\n    host: 10.0.0.7\n",
      "robot.yaml");
  ASSERT_TRUE(result) << result.error().message.c_str();
  const Config& c = result.value();
  EXPECT_EQ(c.loop.period_us, 95'000u);
  EXPECT_EQ(c.stages[index_of(StageId::kPlan)].budget_us, 20'000u);
  EXPECT_EQ(c.stages[index_of(StageId::kPersons)].rate_divisor, 3u);
  EXPECT_EQ(c.stage_table()[index_of(StageId::kPersons)].rate_divisor, 3u);
  EXPECT_TRUE(c.supervisor.camera_required);
  EXPECT_DOUBLE_EQ(c.robot.max_speed_mps, 0.3);
  EXPECT_EQ(c.devices.lidar_driver, LidarDriver::kSim);
  EXPECT_EQ(c.devices.lidar_host, "10.0.0.7");
}

TEST(ConfigFile, AnUnknownKeyNamesTheFileLineKeyAndTheKnownKeys) {
  const std::string m = message_of("loop:\n  perod_us: 1000\n");
  EXPECT_NE(m.find("robot.yaml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("loop.perod_us"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
  EXPECT_NE(m.find("period_us"), std::string::npos) << m;
  const std::string top = message_of("lopo: {}\n");
  EXPECT_NE(top.find("known at the top level"), std::string::npos) << top;
}

TEST(ConfigFile, AValueOutOfRangeNamesTheRange) {
  const std::string m = message_of("loop:\n  period_us: 5\n");
  EXPECT_NE(m.find("loop.period_us"), std::string::npos) << m;
  EXPECT_NE(m.find("10000 to 1000000"), std::string::npos) << m;
  const std::string f = message_of("robot:\n  max_speed_mps: 9.5\n");
  EXPECT_NE(f.find("0.01 to 1"), std::string::npos) << f;
}

TEST(ConfigFile, AWrongTypeIsAnError) {
  EXPECT_NE(message_of("loop:\n  period_us: fast\n").find("not a whole number"), std::string::npos);
  EXPECT_NE(message_of("loop:\n  period_us: -100\n").find("not a whole number"), std::string::npos);
  EXPECT_NE(message_of("loop:\n  period_us: 1.5e5\n").find("not a whole number"),
            std::string::npos);
  EXPECT_NE(message_of("robot:\n  radius_m: wide\n").find("not a number"), std::string::npos);
  EXPECT_NE(message_of("supervisor:\n  camera_required: maybe\n").find("true or false"),
            std::string::npos);
  EXPECT_NE(message_of("devices:\n  lidar:\n    driver: velodyne\n").find("hokuyo_scip, sim"),
            std::string::npos);
  EXPECT_NE(message_of("loop: 100000\n").find("expected a mapping"), std::string::npos);
  EXPECT_NE(message_of("loop:\n  period_us: [1, 2]\n").find("found a list"), std::string::npos);
  EXPECT_NE(message_of("- just\n- a list\n").find("mapping of settings"), std::string::npos);
}

TEST(ConfigFile, ASyntaxErrorGivesTheLine) {
  const std::string m = message_of("loop:\n  period_us: [100\n");
  EXPECT_NE(m.find("robot.yaml:"), std::string::npos) << m;
}

TEST(ConfigFile, BudgetsMustFitThePeriod) {
  const std::string m = message_of("loop:\n  period_us: 20000\n");
  EXPECT_NE(m.find("budgets add up"), std::string::npos) << m;
}

TEST(ConfigFile, TheFlightRecordersRingMustFitASmallRobotPc) {
  // 600 s at 10 Hz: 6,000 cycles of 32 kB, 187 MB, is allowed; at 10 ms cycles (100 Hz, with
  // the budgets shrunk to fit) 1875 MB is not.
  EXPECT_TRUE(load_config_text("recorder:\n  seconds: 600\n", "r.yaml"));
  Config fast;
  fast.loop.period_us = 10'000;
  for (StageConfig& s : fast.stages) s.budget_us = 100;
  fast.recorder.seconds = 600;
  const auto problem = cross_check(fast);
  EXPECT_NE(problem.view().find("needs a 1875 MB ring"), std::string::npos) << problem.c_str();
}

TEST(ConfigFile, TheWalkerRadiusLiesBetweenTheAwarenessRadii) {
  const std::string wide = message_of("planner:\n  social:\n    walker_radius_m: 1.6\n");
  EXPECT_NE(wide.find("walker_radius_m = 1.60 must lie between"), std::string::npos) << wide;
  const std::string narrow = message_of("planner:\n  social:\n    walker_radius_m: 0.5\n");
  EXPECT_NE(narrow.find("aware_radius_m = 0.75"), std::string::npos) << narrow;
  EXPECT_TRUE(load_config_text("planner:\n  social:\n    walker_radius_m: 1.5\n", "r.yaml"));
}

TEST(ConfigFile, TheBaseWatchdogMustOutlastACycle) {
  const std::string m = message_of("devices:\n  base:\n    command_timeout_ms: 100\n");
  EXPECT_NE(m.find("longer than one cycle"), std::string::npos) << m;
}

TEST(ConfigFile, TheCanopenBaseSettingsAreChecked) {
  const std::string mode = message_of("devices:\n  base:\n    mode: 4\n");
  EXPECT_NE(mode.find("devices.base.mode = 4"), std::string::npos) << mode;
  const std::string beat = message_of("devices:\n  base:\n    heartbeat_timeout_ms: 50\n");
  EXPECT_NE(beat.find("must be longer than devices.base.heartbeat_ms = 50"), std::string::npos)
      << beat;
  const std::string offset = message_of("devices:\n  base:\n    caster_offset_m: 0\n");
  EXPECT_NE(offset.find("devices.base.caster_offset_m"), std::string::npos) << offset;
  const std::string link = message_of("sim:\n  base_link: can\n");
  EXPECT_NE(link.find("sim.base_link"), std::string::npos) << link;
  EXPECT_TRUE(
      load_config_text("devices:\n  base:\n    mode: 3\nsim:\n  base_link: direct\n", "r.yaml"));
}

TEST(ConfigFile, AFaceFinderBelongsToTheVisionStages) {
  const std::string m = message_of("perception:\n  gaze: {face_finder: blazeface}\n");
  EXPECT_NE(m.find("set perception.camera_people to vision"), std::string::npos) << m;
  auto c = load_config_text(
      "perception: {camera_people: vision, gaze: {face_finder: haar}}\n"
      "devices: {camera: {driver: sim}}\n",
      "robot.yaml");
  ASSERT_TRUE(c) << c.error().message.c_str();
  EXPECT_EQ(c.value().perception.face_finder, FaceFinderKind::kHaar);
}

TEST(ConfigFile, ThePeopleSearchBelongsToTheVisionStagesAndYoloNeedsItsNetwork) {
  std::string m = message_of("perception:\n  people_search: {finder: hog}\n");
  EXPECT_NE(m.find("set perception.camera_people to vision"), std::string::npos) << m;
  m = message_of(
      "perception: {camera_people: vision, people_search: {finder: yolo}}\n"
      "devices: {camera: {driver: sim}}\n");
  EXPECT_NE(m.find("needs perception.people_search.yolo_model"), std::string::npos) << m;
  auto c = load_config_text(
      "perception: {camera_people: vision, people_search: {finder: hog, slices: 6}}\n"
      "devices: {camera: {driver: sim}}\n",
      "robot.yaml");
  ASSERT_TRUE(c) << c.error().message.c_str();
  EXPECT_EQ(c.value().perception.people_finder, PeopleFinderKind::kHog);
  EXPECT_EQ(c.value().perception.people_search_slices, 6u);
}

TEST(ConfigFile, AMissingFileIsAnError) {
  auto result = load_config_file("/nonexistent/socnav.yaml");
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.view().find("/nonexistent/socnav.yaml"), std::string_view::npos);
}

TEST(ConfigFile, ThePrintedDefaultsReadBackAsTheDefaults) {
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* out = open_memstream(&buffer, &size);
  print_config(Config{}, out);
  std::fclose(out);
  const std::string text(buffer, size);
  std::free(buffer);
  auto result = load_config_text(text.c_str(), "printed");
  ASSERT_TRUE(result) << result.error().message.c_str() << "\n" << text;
  EXPECT_EQ(result.value().devices.lidar_host, "192.168.0.10");
  EXPECT_EQ(result.value().stages[index_of(StageId::kPlan)].budget_us,
            kTargetStageTable[index_of(StageId::kPlan)].budget_us);
}

TEST(ConfigFile, TheShippedConfigurationsLoad) {
  for (const char* name : {"robot.yaml", "sim.yaml"}) {
    const std::string path = std::string(SOCNAV_SOURCE_DIR) + "/firmware/config/" + name;
    auto result = load_config_file(path.c_str());
    EXPECT_TRUE(result) << result.error().message.c_str();
  }
}

}  // namespace
}  // namespace socnav::firmware
