#include "socnav/firmware/command_channel.hpp"

#include <gtest/gtest.h>

#include <string>

#include "socnav/hal/alloc_counter.hpp"
#include "socnav/hal/sim/memory_command_link.hpp"

namespace socnav::firmware {
namespace {

// A robot that takes goals east of x = 0 only, and says how many commands it carried out.
class FakeTarget final : public CommandTarget {
 public:
  bool execute(const Command& command, hal::TimeNs, JsonWriter& reply,
               hal::FixedString<256>& refusal) override {
    if (command.kind == CommandKind::kGoal && command.x_m < 0.0) {
      refusal.assign("west is a wall");
      return false;
    }
    ++executed;
    reply.value("done", to_string(command.kind));
    return true;
  }
  void write_status(JsonWriter& out, hal::TimeNs now_ns) const override {
    out.value("goal_state", "none");
    out.value("time_s", hal::ns_to_s(now_ns));
  }
  int executed = 0;
};

class CommandChannelTest : public ::testing::Test {
 protected:
  void SetUp() override { channel_.configure(&link_, config_); }
  std::string reply() {
    hal::sim::MemoryCommandLink::Message m;
    return link_.take_reply(m) ? std::string(m.view()) : std::string("(none)");
  }
  hal::sim::MemoryCommandLink link_;
  CommandConfig config_;
  CommandChannel channel_;
  FakeTarget target_;
};

TEST_F(CommandChannelTest, AnswersEachCommandOnOneLine) {
  ASSERT_TRUE(link_.post(R"({"cmd":"goal","x":1,"y":2,"id":9})"));
  ASSERT_TRUE(link_.post(R"({"cmd":"status"})"));
  channel_.service(target_, 2 * hal::kNsPerS);
  EXPECT_EQ(reply(), "{\"ok\":true,\"id\":9,\"cmd\":\"goal\",\"done\":\"goal\"}\n");
  EXPECT_EQ(reply(), "{\"ok\":true,\"cmd\":\"status\",\"goal_state\":\"none\",\"time_s\":2}\n");
  EXPECT_EQ(target_.executed, 1);
  EXPECT_EQ(channel_.counters().executed, 2u);
  EXPECT_EQ(channel_.counters().errors(), 0u);
}

TEST_F(CommandChannelTest, RefusesEachBadLineWithAnErrorAndCountsIt) {
  ASSERT_TRUE(link_.post("{\"cmd\":"));
  ASSERT_TRUE(link_.post(R"({"cmd":"dance","id":3})"));
  ASSERT_TRUE(link_.post(std::string(CommandChannel::kMaxLineBytes + 10, ' ')));
  ASSERT_TRUE(link_.post(R"({"cmd":"goal","x":-1,"y":0})"));
  channel_.service(target_, 0);
  EXPECT_NE(reply().find("\"ok\":false,\"error\":\"malformed\""), std::string::npos);
  EXPECT_NE(reply().find("\"ok\":false,\"id\":3,\"error\":\"unknown_command\""), std::string::npos);
  EXPECT_NE(reply().find("\"error\":\"oversized\""), std::string::npos);
  EXPECT_NE(reply().find("\"error\":\"refused\",\"message\":\"west is a wall\""),
            std::string::npos);
  const CommandCounters& c = channel_.counters();
  EXPECT_EQ(c.malformed, 1u);
  EXPECT_EQ(c.unknown, 1u);
  EXPECT_EQ(c.oversized, 1u);
  EXPECT_EQ(c.refused, 1u);
  EXPECT_EQ(c.executed, 0u);
  EXPECT_EQ(target_.executed, 0);
}

TEST_F(CommandChannelTest, CarriesOutABoundedNumberACycleAndRefusesTheRestAsAFlood) {
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(link_.post(R"({"cmd":"stop"})"));
  channel_.service(target_, 0);
  EXPECT_EQ(target_.executed, static_cast<int>(CommandChannel::kMaxCommandsPerCycle));
  EXPECT_EQ(channel_.counters().flood, 10u - CommandChannel::kMaxCommandsPerCycle);
  int flood_replies = 0;
  for (int i = 0; i < 10; ++i)
    flood_replies += reply().find("\"error\":\"flood\"") != std::string::npos;
  EXPECT_EQ(flood_replies, 10 - static_cast<int>(CommandChannel::kMaxCommandsPerCycle));
}

TEST_F(CommandChannelTest, OffLoopbackEveryCommandNeedsTheSecret) {
  link_.set_loopback_only(false);
  config_.secret.assign("s3cret");
  channel_.configure(&link_, config_);
  ASSERT_TRUE(link_.post(R"({"cmd":"stop"})"));
  ASSERT_TRUE(link_.post(R"({"cmd":"stop","secret":"s3cres"})"));
  ASSERT_TRUE(link_.post(R"({"cmd":"stop","secret":"s3cret"})"));
  channel_.service(target_, 0);
  EXPECT_NE(reply().find("\"error\":\"unauthenticated\""), std::string::npos);
  EXPECT_NE(reply().find("wrong secret"), std::string::npos);
  EXPECT_NE(reply().find("\"ok\":true"), std::string::npos);
  EXPECT_EQ(channel_.counters().unauthenticated, 2u);
  EXPECT_EQ(target_.executed, 1);
}

TEST_F(CommandChannelTest, OffLoopbackWithoutASecretNothingIsCarriedOut) {
  link_.set_loopback_only(false);
  ASSERT_TRUE(link_.post(R"({"cmd":"stop","secret":""})"));
  channel_.service(target_, 0);
  EXPECT_EQ(target_.executed, 0);
  EXPECT_EQ(channel_.counters().unauthenticated, 1u);
}

TEST_F(CommandChannelTest, SendsTelemetryToWatchersAtItsRateUntilTheirLeaseEnds) {
  config_.telemetry_period_ms = 500;
  channel_.configure(&link_, config_);
  channel_.publish(target_, 0);
  EXPECT_EQ(reply(), "(none)");  // nobody watches
  ASSERT_TRUE(link_.post(R"({"cmd":"watch"})"));
  channel_.service(target_, 0);
  EXPECT_NE(reply().find("\"lease_s\":10"), std::string::npos);
  int telemetry = 0;
  for (hal::TimeNs t = 0; t <= 12 * hal::kNsPerS; t += 100 * hal::kNsPerMs) {
    channel_.publish(target_, t);
    for (std::string r = reply(); r != "(none)"; r = reply()) {
      EXPECT_EQ(r.rfind("{\"type\":\"telemetry\",\"goal_state\":\"none\"", 0), 0u) << r;
      ++telemetry;
    }
  }
  EXPECT_EQ(telemetry, 21);  // 0, 0.5, ..., 10 s; then the lease has run out
  EXPECT_EQ(channel_.watchers(), 0u);
}

TEST_F(CommandChannelTest, ServicesWithoutTheHeap) {
  for (int i = 0; i < 8; ++i) ASSERT_TRUE(link_.post(i % 2 ? R"({"cmd":"status"})" : "{bad"));
  const hal::alloc::Scope scope;
  channel_.service(target_, 0);
  channel_.publish(target_, 0);
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
}  // namespace socnav::firmware
