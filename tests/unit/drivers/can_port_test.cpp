#include "socnav/drivers/base/can_port.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>

#include "socnav/drivers/base/canopen_frames.hpp"

namespace socnav::drivers::base {
namespace {

// The same behaviour through either kind of pair: the socket the simulated drives use, and the
// memory link the fuzzer uses.
enum class PairKind { kSocket, kMemory };

class CanPortPair : public ::testing::TestWithParam<PairKind> {
 protected:
  void SetUp() override {
    if (GetParam() == PairKind::kSocket) {
      ASSERT_TRUE(CanPort::open_pair(near_, far_));
    } else {
      CanPort::open_memory_pair(link_, near_, far_);
    }
  }

  CanMemoryLink link_;  // outlives the ends
  CanPort near_, far_;
};

TEST_P(CanPortPair, APairCarriesWholeFramesBothWaysWithoutBlocking) {
  CanPort& master = near_;
  CanPort& drive = far_;
  CanFrame got;
  EXPECT_FALSE(master.receive(got));  // nothing yet: returns at once
  ASSERT_TRUE(master.send(sdo_write_frame(1, 0x6060, 0, 3, 1)));
  ASSERT_TRUE(master.send(sync_frame()));
  ASSERT_TRUE(drive.receive(got));
  EXPECT_EQ(got.id, 0x601u);
  EXPECT_EQ(got.dlc, 8);
  EXPECT_EQ(got.data[4], 3);
  ASSERT_TRUE(drive.receive(got));
  EXPECT_EQ(got.id, 0x080u);
  EXPECT_FALSE(drive.receive(got));
  ASSERT_TRUE(drive.send(heartbeat_frame(1, NmtState::kBootUp)));
  EXPECT_TRUE(master.wait_readable(100 * hal::kNsPerMs));
  ASSERT_TRUE(master.receive(got));
  EXPECT_EQ(got.id, 0x701u);
}

TEST_P(CanPortPair, ErrorFramesSetTheBusHealthAndAreNotHandedOn) {
  CanPort& master = near_;
  CanPort& bus = far_;
  CanFrame passive;
  passive.id = kCanErrorFlag | 0x004;  // controller problem
  passive.dlc = 8;
  passive.data[1] = 0x20;  // transmit error passive
  CanFrame off;
  off.id = kCanErrorFlag | 0x040;  // bus-off
  off.dlc = 8;
  ASSERT_TRUE(bus.send(passive));
  ASSERT_TRUE(bus.send(off));
  ASSERT_TRUE(bus.send(heartbeat_frame(2, NmtState::kOperational)));
  CanFrame got;
  ASSERT_TRUE(master.receive(got));
  EXPECT_EQ(got.id, 0x702u);  // the error frames were read past
  EXPECT_TRUE(master.health().bus_off);
  EXPECT_TRUE(master.health().error_passive);
  EXPECT_EQ(master.health().error_frames, 2u);
  CanFrame restarted;
  restarted.id = kCanErrorFlag | 0x100;
  restarted.dlc = 8;
  CanFrame active;
  active.id = kCanErrorFlag | 0x004;
  active.dlc = 8;
  active.data[1] = 0x40;  // back to error active
  ASSERT_TRUE(bus.send(restarted));
  ASSERT_TRUE(bus.send(active));
  EXPECT_FALSE(master.receive(got));
  EXPECT_FALSE(master.health().bus_off);
  EXPECT_FALSE(master.health().error_passive);
}

TEST_P(CanPortPair, AFrameClaimingMoreThanEightBytesIsCountedAndSkipped) {
  CanPort& master = near_;
  CanPort& peer = far_;
  CanFrame bad_dlc = sync_frame();
  bad_dlc.dlc = 9;
  ASSERT_TRUE(peer.send(bad_dlc));
  ASSERT_TRUE(peer.send(sync_frame()));
  CanFrame got;
  ASSERT_TRUE(master.receive(got));
  EXPECT_EQ(got.dlc, 0);
  EXPECT_EQ(master.health().malformed, 1u);
}

TEST_P(CanPortPair, AFloodOfErrorFramesCannotHoldAReceive) {
  CanPort& master = near_;
  CanPort& bus = far_;
  CanFrame error;
  error.id = kCanErrorFlag | 0x004;
  error.dlc = 8;
  for (int k = 0; k < 2 * CanPort::kMaxSkippedPerReceive; ++k) ASSERT_TRUE(bus.send(error));
  ASSERT_TRUE(bus.send(sync_frame()));
  CanFrame got;
  EXPECT_FALSE(master.receive(got));  // gave up after its share of error frames
  EXPECT_EQ(master.health().error_frames,
            static_cast<std::uint32_t>(CanPort::kMaxSkippedPerReceive + 1));
  ASSERT_TRUE(master.receive(got));  // the data frame behind them, on the next call
  EXPECT_EQ(got.id, 0x080u);
  EXPECT_EQ(master.health().error_frames,
            static_cast<std::uint32_t>(2 * CanPort::kMaxSkippedPerReceive));
}

INSTANTIATE_TEST_SUITE_P(BothKinds, CanPortPair,
                         ::testing::Values(PairKind::kSocket, PairKind::kMemory),
                         [](const ::testing::TestParamInfo<PairKind>& kind) {
                           return kind.param == PairKind::kSocket ? "Socket" : "Memory";
                         });

TEST(CanPort, AFullTransmitQueueIsRetriedThenDroppedWithoutBlocking) {
  CanPort master, drive;  // nobody reads the drive's end
  ASSERT_TRUE(CanPort::open_pair(master, drive));
  int sent = 0;
  while (sent < 1'000'000 && master.send(sync_frame())) ++sent;
  ASSERT_LT(sent, 1'000'000);
  EXPECT_GT(sent, 0);
  EXPECT_EQ(master.health().send_drops, 1u);
  EXPECT_EQ(master.health().send_retries, static_cast<std::uint32_t>(CanPort::kSendAttempts));
  CanFrame got;
  ASSERT_TRUE(drive.receive(got));  // once the far end reads, there is room again
  EXPECT_TRUE(master.send(sync_frame()));
}

TEST(CanPort, AFullMemoryLinkDropsAtOnceAndTakesFramesOnceRead) {
  CanMemoryLink link;
  CanPort master, drive;  // nobody reads the drive's end
  CanPort::open_memory_pair(link, master, drive);
  EXPECT_TRUE(master.is_open());
  for (std::size_t k = 0; k < CanMemoryLink::kFramesEachWay; ++k)
    ASSERT_TRUE(master.send(sync_frame()));
  EXPECT_FALSE(master.send(sync_frame()));
  EXPECT_EQ(master.health().send_drops, 1u);
  EXPECT_EQ(master.health().send_retries, 0u);  // nothing drains a memory queue meanwhile
  CanFrame got;
  ASSERT_TRUE(drive.receive(got));
  EXPECT_TRUE(master.send(sync_frame()));
  master.close();
  EXPECT_FALSE(master.is_open());
  EXPECT_FALSE(master.send(sync_frame()));
}

TEST(CanPort, AClosedPortNeitherSendsNorReceives) {
  CanPort port;
  CanFrame f;
  EXPECT_FALSE(port.send(sync_frame()));
  EXPECT_FALSE(port.receive(f));
  EXPECT_FALSE(port.wait_readable(0));
  EXPECT_EQ(port.health().send_drops, 1u);
}

TEST(CanPort, SocketCanNamesWhatIsMissing) {
  CanPort port;
  const std::array<std::uint32_t, 1> ids{0x701};
  const hal::Status bad = port.open_socketcan("", ids);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, hal::ErrorCode::kInvalidArgument);
  const hal::Status none = port.open_socketcan("nocan9", ids);
  ASSERT_FALSE(none);
  const std::string m(none.error().message.view());
  // Without AF_CAN in the kernel (this build machine, CI) or without the interface, each says so.
  if (none.error().code == hal::ErrorCode::kUnavailable) {
    EXPECT_NE(m.find("this kernel has no SocketCAN"), std::string::npos) << m;
  } else {
    EXPECT_EQ(none.error().code, hal::ErrorCode::kNotFound) << m;
    EXPECT_NE(m.find("nocan9: no such interface"), std::string::npos) << m;
  }
  EXPECT_FALSE(port.is_open());
}

TEST(CanPort, SocketCanCarriesFramesOnVcan0WhereItExists) {
  CanPort a, b;
  const hal::Status opened = a.open_socketcan("vcan0", {});
  if (!opened) GTEST_SKIP() << "no vcan0 here: " << opened.error().message.c_str();
  ASSERT_TRUE(b.open_socketcan("vcan0", {}));
  ASSERT_TRUE(a.send(nmt_frame(NmtCommand::kStart, 0)));
  ASSERT_TRUE(b.wait_readable(100 * hal::kNsPerMs));
  CanFrame got;
  ASSERT_TRUE(b.receive(got));
  EXPECT_EQ(got.id, 0x000u);
  EXPECT_EQ(got.data[0], 0x01);
}

}  // namespace
}  // namespace socnav::drivers::base
