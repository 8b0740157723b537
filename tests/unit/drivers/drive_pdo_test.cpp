// The base's PDO layouts and set-up writes, against bytes worked by hand from CiA 301 and 402.
#include "socnav/drivers/base/drive_pdo.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "socnav/drivers/base/canopen_frames.hpp"

namespace socnav::drivers::base {
namespace {

std::vector<int> bytes(const CanFrame& f) {
  return {f.data.begin(), f.data.begin() + f.dlc};
}

TEST(DrivePdo, Rpdo1CarriesTheControlwordThenTheTargetVelocityLittleEndian) {
  // Enable operation and -1000 units: 0x201: 0F 00 18 FC FF FF.
  const CanFrame f = rpdo1_frame(1, {0x000F, -1000});
  EXPECT_EQ(f.id, 0x201u);
  EXPECT_EQ(bytes(f), (std::vector<int>{0x0F, 0x00, 0x18, 0xFC, 0xFF, 0xFF}));
  const auto back = decode_rpdo1(f, 1);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->target_velocity, -1000);
  EXPECT_FALSE(decode_rpdo1(f, 2));  // another node's
}

TEST(DrivePdo, TpdosCarryTheStatuswordVelocityAndPosition) {
  // Operation enabled, remote, voltage on (0x0237), 22472 units/s: 0x183: 37 02 C8 57 00 00.
  const CanFrame f = tpdo1_frame(3, {0x0237, 22472});
  EXPECT_EQ(f.id, 0x183u);
  EXPECT_EQ(bytes(f), (std::vector<int>{0x37, 0x02, 0xC8, 0x57, 0x00, 0x00}));
  EXPECT_EQ(decode_tpdo1(f, 3)->statusword, 0x0237);
  // Position -2, error code 0x2310: 0x282: FE FF FF FF 10 23.
  const CanFrame p = tpdo2_frame(2, {-2, 0x2310});
  EXPECT_EQ(p.id, 0x282u);
  EXPECT_EQ(bytes(p), (std::vector<int>{0xFE, 0xFF, 0xFF, 0xFF, 0x10, 0x23}));
  EXPECT_EQ(decode_tpdo2(p, 2)->position_actual, -2);
  EXPECT_EQ(decode_tpdo2(p, 2)->error_code, 0x2310);
  CanFrame short_one = p;
  short_one.dlc = 5;
  EXPECT_FALSE(decode_tpdo2(short_one, 2));
}

TEST(DrivePdo, TheSetUpMapsEachPdoInCiA301sOrder) {
  std::array<SdoWrite, kDriveSetupWrites> store{};
  DriveSettings s;
  s.acceleration = 22500;
  const std::span<const SdoWrite> w = drive_setup(2, s, store);
  ASSERT_EQ(w.size(), 27u);
  // Heartbeat first, 50 ms: 0x602: 2B 17 10 00 32 00 00 00.
  const CanFrame hb = sdo_write_frame(2, w[0].index, w[0].sub, w[0].value, w[0].size);
  EXPECT_EQ(bytes(hb), (std::vector<int>{0x2B, 0x17, 0x10, 0x00, 0x32, 0x00, 0x00, 0x00}));
  // RPDO1: disable (bit 31), every SYNC, count 0, the two entries, count 2, enable.
  EXPECT_EQ(w[1].index, 0x1400);
  EXPECT_EQ(w[1].value, 0x80000202u);
  EXPECT_EQ(w[2].value, 1u);
  EXPECT_EQ(w[3].index, 0x1600);
  EXPECT_EQ(w[3].value, 0u);
  EXPECT_EQ(w[4].value, 0x60400010u);
  EXPECT_EQ(w[5].value, 0x60FF0020u);
  EXPECT_EQ(w[6].value, 2u);
  EXPECT_EQ(w[7].value, 0x202u);
  EXPECT_EQ(w[11].value, 0x60410010u);
  EXPECT_EQ(w[12].value, 0x606C0020u);
  EXPECT_EQ(w[15].value, 0x80000282u);
  EXPECT_EQ(w[18].value, 0x60640020u);
  EXPECT_EQ(w[19].value, 0x603F0010u);
  EXPECT_EQ(w[20].value, 2u);
  // Then the mode and the ramps: 0x6060 = 9 is 2F 60 60 00 09 00 00 00.
  EXPECT_EQ(w[22].index, 0x6060);
  const CanFrame mode = sdo_write_frame(2, w[22].index, w[22].sub, w[22].value, w[22].size);
  EXPECT_EQ(bytes(mode), (std::vector<int>{0x2F, 0x60, 0x60, 0x00, 0x09, 0x00, 0x00, 0x00}));
  EXPECT_EQ(w[23].index, 0x6083);
  EXPECT_EQ(w[23].value, 22500u);
  // Last, the mode the drive took, read back: 0x602: 40 61 60 00 00 00 00 00.
  EXPECT_TRUE(w[26].check);
  EXPECT_EQ(w[26].index, 0x6061);
  EXPECT_EQ(w[26].value, 9u);
}

}  // namespace
}  // namespace socnav::drivers::base
