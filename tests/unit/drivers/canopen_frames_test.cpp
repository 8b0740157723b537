#include "socnav/drivers/base/canopen_frames.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace socnav::drivers::base {
namespace {

std::vector<int> bytes(const CanFrame& f) {
  return std::vector<int>(f.data.begin(), f.data.begin() + f.dlc);
}

CanFrame received(std::uint32_t id, std::vector<std::uint8_t> data) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(data.size());
  std::memcpy(f.data.data(), data.data(), data.size());
  return f;
}

// The protocol card's worked examples and CiA 301's layouts.
TEST(CanopenFrames, SdoWritesMatchTheWorkedBytes) {
  const CanFrame mode = sdo_write_frame(1, 0x6060, 0, 3, 1);  // modes of operation = 3
  EXPECT_EQ(mode.id, 0x601u);
  EXPECT_EQ(bytes(mode), (std::vector<int>{0x2F, 0x60, 0x60, 0x00, 0x03, 0x00, 0x00, 0x00}));
  const CanFrame velocity =
      sdo_write_frame(1, 0x60FF, 0, static_cast<std::uint32_t>(std::int32_t{-1000}), 4);
  EXPECT_EQ(bytes(velocity), (std::vector<int>{0x23, 0xFF, 0x60, 0x00, 0x18, 0xFC, 0xFF, 0xFF}));
  // Two bytes (the heartbeat producer time, 0x1017 = 100 ms) and three, to node 3.
  const CanFrame heartbeat = sdo_write_frame(3, 0x1017, 0, 100, 2);
  EXPECT_EQ(heartbeat.id, 0x603u);
  EXPECT_EQ(bytes(heartbeat), (std::vector<int>{0x2B, 0x17, 0x10, 0x00, 0x64, 0x00, 0x00, 0x00}));
  EXPECT_EQ(sdo_write_frame(3, 0x2000, 5, 0xAABBCCDD, 3).data[0], 0x27);
  EXPECT_EQ(sdo_write_frame(3, 0x2000, 5, 0xAABBCCDD, 3).data[7], 0x00);  // only three bytes
  // A read of the statusword from node 2.
  const CanFrame read = sdo_read_frame(2, 0x6041, 0);
  EXPECT_EQ(read.id, 0x602u);
  EXPECT_EQ(bytes(read), (std::vector<int>{0x40, 0x41, 0x60, 0x00, 0, 0, 0, 0}));
}

TEST(CanopenFrames, SdoRepliesDecodeByKind) {
  auto written = decode_sdo_reply(received(0x581, {0x60, 0x60, 0x60, 0x00, 0, 0, 0, 0}), 1);
  ASSERT_TRUE(written);
  EXPECT_EQ(written->kind, SdoReply::Kind::kWritten);
  EXPECT_EQ(written->index, 0x6060);
  // A statusword 0x0237 (two bytes, 0x4B) and a position (four, 0x43).
  auto status =
      decode_sdo_reply(received(0x582, {0x4B, 0x41, 0x60, 0x00, 0x37, 0x02, 0xEE, 0xEE}), 2);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->kind, SdoReply::Kind::kRead);
  EXPECT_EQ(status->size, 2);
  EXPECT_EQ(status->value, 0x0237u);  // the unused bytes are not part of it
  auto position =
      decode_sdo_reply(received(0x582, {0x43, 0x64, 0x60, 0x00, 0x18, 0xFC, 0xFF, 0xFF}), 2);
  ASSERT_TRUE(position);
  EXPECT_EQ(static_cast<std::int32_t>(position->value), -1000);
  auto mode = decode_sdo_reply(received(0x582, {0x4F, 0x61, 0x60, 0x00, 0x09, 0, 0, 0}), 2);
  ASSERT_TRUE(mode);
  EXPECT_EQ(mode->size, 1);
  EXPECT_EQ(mode->value, 9u);
  // An abort: object does not exist.
  auto abort =
      decode_sdo_reply(received(0x583, {0x80, 0x00, 0x20, 0x01, 0x00, 0x00, 0x02, 0x06}), 3);
  ASSERT_TRUE(abort);
  EXPECT_EQ(abort->kind, SdoReply::Kind::kAborted);
  EXPECT_EQ(abort->abort_code, 0x06020000u);
  EXPECT_STREQ(sdo_abort_text(abort->abort_code), "object does not exist in the object dictionary");
  EXPECT_STREQ(sdo_abort_text(0x12345678), "unknown abort code");
  EXPECT_EQ(bytes(sdo_abort_frame(3, 0x2000, 1, 0x06020000)),
            (std::vector<int>{0x80, 0x00, 0x20, 0x01, 0x00, 0x00, 0x02, 0x06}));
}

TEST(CanopenFrames, ForeignOrMalformedSdoFramesAreNotReplies) {
  const std::vector<std::uint8_t> ok{0x60, 0x60, 0x60, 0x00, 0, 0, 0, 0};
  EXPECT_FALSE(decode_sdo_reply(received(0x582, ok), 1));            // another node's
  EXPECT_FALSE(decode_sdo_reply(received(0x601, ok), 1));            // a request, not a reply
  EXPECT_FALSE(decode_sdo_reply(received(0x581, {0x60, 0x60}), 1));  // short
  EXPECT_FALSE(
      decode_sdo_reply(received(0x581, {0x41, 0x08, 0x10, 0x00, 9, 0, 0, 0}), 1));  // segmented
  EXPECT_FALSE(decode_sdo_reply(received(0x581 | kCanRemoteFlag, ok), 1));
  EXPECT_FALSE(decode_sdo_reply(received(0x581, ok), 0));
}

TEST(CanopenFrames, NmtSyncAndHeartbeatLayouts) {
  const CanFrame start = nmt_frame(NmtCommand::kStart, 2);
  EXPECT_EQ(start.id, 0x000u);
  EXPECT_EQ(bytes(start), (std::vector<int>{0x01, 0x02}));
  EXPECT_EQ(bytes(nmt_frame(NmtCommand::kPreOperational, 0)), (std::vector<int>{0x80, 0x00}));
  EXPECT_EQ(bytes(nmt_frame(NmtCommand::kResetNode, 1)), (std::vector<int>{0x81, 0x01}));
  EXPECT_EQ(bytes(nmt_frame(NmtCommand::kResetCommunication, 1)), (std::vector<int>{0x82, 0x01}));
  EXPECT_EQ(bytes(nmt_frame(NmtCommand::kStop, 3)), (std::vector<int>{0x02, 0x03}));
  const CanFrame sync = sync_frame();
  EXPECT_EQ(sync.id, 0x080u);
  EXPECT_EQ(sync.dlc, 0);
  const CanFrame boot = heartbeat_frame(2, NmtState::kBootUp);
  EXPECT_EQ(boot.id, 0x702u);
  EXPECT_EQ(bytes(boot), (std::vector<int>{0x00}));
  auto operational = decode_heartbeat(received(0x703, {0x05}));
  ASSERT_TRUE(operational);
  EXPECT_EQ(operational->node, 3);
  EXPECT_EQ(operational->state, NmtState::kOperational);
  auto toggled = decode_heartbeat(received(0x701, {0xFF}));  // node guarding's toggle bit set
  ASSERT_TRUE(toggled);
  EXPECT_EQ(toggled->state, NmtState::kPreOperational);
  EXPECT_FALSE(decode_heartbeat(received(0x701, {0x33})));        // no such state
  EXPECT_FALSE(decode_heartbeat(received(0x701, {0x05, 0x00})));  // two bytes
  EXPECT_FALSE(decode_heartbeat(received(0x700, {0x05})));        // node 0
  EXPECT_FALSE(decode_heartbeat(received(0x780, {0x05})));        // past node 127
}

TEST(CanopenFrames, EmergenciesRoundTripAndSyncIsNoEmergency) {
  // Node 1: 0x2310 (current, continuous over-current), error register 0x03 (generic, current).
  auto e = decode_emergency(received(0x081, {0x10, 0x23, 0x03, 1, 2, 3, 4, 5}));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->node, 1);
  EXPECT_EQ(e->error_code, 0x2310);
  EXPECT_EQ(e->error_register, 0x03);
  EXPECT_EQ(e->manufacturer[4], 5);
  EXPECT_EQ(bytes(emergency_frame(*e)), (std::vector<int>{0x10, 0x23, 0x03, 1, 2, 3, 4, 5}));
  EXPECT_FALSE(decode_emergency(sync_frame()));
  EXPECT_FALSE(decode_emergency(received(0x081, {0x10, 0x23})));
}

TEST(CanopenFrames, PdoMappingEntries) {
  EXPECT_EQ(pdo_mapping_entry(0x6040, 0, 16), 0x60400010u);  // controlword
  EXPECT_EQ(pdo_mapping_entry(0x60FF, 0, 32), 0x60FF0020u);  // target velocity
}

TEST(CanopenServerFrames, AnExpeditedRequestIsReadAsTheServerSeesIt) {
  // 0x601: 2F 60 60 00 03 00 00 00 asks node 1 to write one byte, 3, to 0x6060:00.
  const std::optional<SdoRequest> w = decode_sdo_request(sdo_write_frame(1, 0x6060, 0, 3, 1), 1);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->kind, SdoRequest::Kind::kWrite);
  EXPECT_EQ(w->index, 0x6060);
  EXPECT_EQ(w->value, 3u);
  EXPECT_EQ(w->size, 1);
  EXPECT_FALSE(decode_sdo_request(sdo_write_frame(1, 0x6060, 0, 3, 1), 2));
  const std::optional<SdoRequest> r = decode_sdo_request(sdo_read_frame(3, 0x6041, 0), 3);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, SdoRequest::Kind::kRead);
}

TEST(CanopenServerFrames, TheRepliesAreTheBytesTheClientDecodes) {
  // Written: 0x581: 60 60 60 00 00 00 00 00. Read two bytes 0x0237: 0x583: 4B 41 60 00 37 02 00 00.
  const CanFrame written = sdo_written_frame(1, 0x6060, 0);
  EXPECT_EQ(written.id, 0x581u);
  EXPECT_EQ(written.data[0], 0x60);
  EXPECT_EQ(decode_sdo_reply(written, 1)->kind, SdoReply::Kind::kWritten);
  const CanFrame read = sdo_read_reply_frame(3, 0x6041, 0, 0x0237, 2);
  EXPECT_EQ(read.data[0], 0x4B);
  EXPECT_EQ(read.data[4], 0x37);
  EXPECT_EQ(read.data[5], 0x02);
  const std::optional<SdoReply> back = decode_sdo_reply(read, 3);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->value, 0x0237u);
  EXPECT_EQ(back->size, 2);
}

TEST(CanopenServerFrames, NmtCommandsDecodeAndUnknownOnesDoNot) {
  // Reset node, every node: 0x000: 81 00.
  const std::optional<NmtRequest> reset = decode_nmt(nmt_frame(NmtCommand::kResetNode, 0));
  ASSERT_TRUE(reset);
  EXPECT_EQ(reset->command, NmtCommand::kResetNode);
  EXPECT_EQ(reset->node, 0);
  CanFrame odd = nmt_frame(NmtCommand::kStart, 2);
  odd.data[0] = 0x03;
  EXPECT_FALSE(decode_nmt(odd));
  odd = nmt_frame(NmtCommand::kStart, 2);
  odd.dlc = 1;
  EXPECT_FALSE(decode_nmt(odd));
}

}  // namespace
}  // namespace socnav::drivers::base
