#include "socnav/drivers/hokuyo/scip_reply.hpp"

#include <gtest/gtest.h>

#include <string>

#include "socnav/drivers/hokuyo/reply_framer.hpp"
#include "socnav/drivers/hokuyo/scip_codec.hpp"
#include "socnav/drivers/hokuyo/scip_scan.hpp"
#include "socnav/drivers/hokuyo/sensor_info.hpp"

namespace socnav::drivers::hokuyo {
namespace {

// A one-step MD data reply built by hand: step 384, 254 mm, at 1000 ms.
constexpr std::string_view kOneStep = "MD0384038400000\n99b\n00?Xg\n03nA\n\n";

TEST(ReplyFramer, FramesRepliesSplitAnywhere) {
  const std::string stream = std::string("BM\n00P\n\n") + std::string(kOneStep) + "QT\n00P\n\n";
  for (std::size_t chunk = 1; chunk <= stream.size(); ++chunk) {
    ReplyFramer framer;
    std::string echoes;
    for (std::size_t at = 0; at < stream.size(); at += chunk) {
      framer.append(std::string_view(stream).substr(at, chunk));
      std::string_view reply;
      while (framer.next(reply)) echoes += std::string(reply.substr(0, 2)) + ",";
    }
    EXPECT_EQ(echoes, "BM,MD,QT,") << "chunk " << chunk;
    EXPECT_EQ(framer.buffered(), 0u);
  }
}

TEST(ReplyFramer, DropsAnOverlongReplyAndResynchronises) {
  ReplyFramer framer;
  const std::string junk(ReplyFramer::kCapacity + 100, 'x');
  framer.append(junk);
  framer.append("\n\nBM\n00P\n\n");
  std::string_view reply;
  ASSERT_TRUE(framer.next(reply));
  EXPECT_EQ(reply, "BM\n00P");
  EXPECT_EQ(framer.overflows(), 1u);
  EXPECT_FALSE(framer.next(reply));
}

TEST(ScipReply, SplitsEchoStatusAndLines) {
  ScipReply reply;
  ASSERT_EQ(parse_reply(kOneStep.substr(0, kOneStep.size() - 2), reply), ReplyParse::kOk);
  EXPECT_EQ(reply.command(), "MD");
  EXPECT_TRUE(reply.status_is("99"));
  ASSERT_EQ(reply.line_count, 2u);
  EXPECT_EQ(reply.lines[0], "00?Xg");
  ASSERT_EQ(parse_reply("BM;tag7\n02R", reply), ReplyParse::kOk);
  EXPECT_EQ(reply.echo_command(), "BM");
  EXPECT_TRUE(reply.status_is("02"));
  ASSERT_EQ(parse_reply("BM\n02S", reply), ReplyParse::kOk);
  EXPECT_FALSE(reply.status_checksum_ok);
  EXPECT_EQ(parse_reply("BM", reply), ReplyParse::kNoStatus);
}

TEST(ScipScan, DecodesAScanWhoseValuesStraddleLines) {
  // Steps 0..29 at 1000 + 7 i mm: 90 characters, so value 21 straddles the 64-character line.
  std::string data;
  for (std::uint32_t i = 0; i < 30; ++i) {
    char v[3];
    encode_value(1000 + 7 * i, 3, v);
    data.append(v, 3);
  }
  std::string payload = "00?Xg\n";
  for (std::size_t at = 0; at < data.size(); at += 64) {
    const std::string line = data.substr(at, 64);
    payload += line + checksum_of(line) + "\n";
  }
  const std::string block = "MD0000002901000\n99b\n" + payload.substr(0, payload.size() - 1);
  ScipReply reply;
  ASSERT_EQ(parse_reply(block, reply), ReplyParse::kOk);
  ScanEcho echo;
  ASSERT_TRUE(parse_scan_echo(reply.echo, echo));
  EXPECT_EQ(echo.request.value_count(), 30u);
  DecodedScan scan;
  std::uint32_t bad = 0;
  ASSERT_EQ(decode_scan(reply, echo.request, scan, bad), ScanDecode::kOk);
  EXPECT_EQ(scan.timestamp_ms, 1000u);
  ASSERT_EQ(scan.count, 30u);
  for (std::uint32_t i = 0; i < 30; ++i) EXPECT_EQ(scan.range_mm[i], 1000 + 7 * i);

  // One flipped character: the line's checksum catches it, and says which line.
  std::string corrupt = block;
  corrupt[corrupt.find("\n", 28) + 3] ^= 0x01;
  ASSERT_EQ(parse_reply(corrupt, reply), ReplyParse::kOk);
  EXPECT_EQ(decode_scan(reply, echo.request, scan, bad), ScanDecode::kChecksum);
  EXPECT_EQ(bad, 2u);  // payload line 2: the second data line
  // A truncated timestamp line, and a scan shorter than requested.
  ASSERT_EQ(parse_reply("MD0000002901000\n99b\n00?g\n", reply), ReplyParse::kOk);
  EXPECT_EQ(decode_scan(reply, echo.request, scan, bad), ScanDecode::kNoTimestamp);
  ASSERT_EQ(parse_reply("MD0000002901000\n99b\n00?Xg\n03nA", reply), ReplyParse::kOk);
  EXPECT_EQ(decode_scan(reply, echo.request, scan, bad), ScanDecode::kWrongLength);
}

TEST(ScipScan, ParsesScanEchoes) {
  ScanEcho echo;
  ASSERT_TRUE(parse_scan_echo("ME0000108001299;abc", echo));
  EXPECT_TRUE(echo.request.with_intensity);
  EXPECT_EQ(echo.request.end_step, 1080);
  EXPECT_EQ(echo.request.cluster, 1);
  EXPECT_EQ(echo.skip, 2);
  EXPECT_EQ(echo.remaining, 99);
  ASSERT_TRUE(parse_scan_echo("GD0000108003", echo));
  EXPECT_EQ(echo.request.value_count(), 361u);  // 1081 steps in clusters of 3
  EXPECT_FALSE(parse_scan_echo("MD00001080", echo));
  EXPECT_FALSE(parse_scan_echo("MDx000108000000", echo));
  EXPECT_FALSE(parse_scan_echo("VV0000108000000", echo));
}

TEST(SensorInfo, ParsesParametersAndRejectsBadOnes) {
  // Lines joined by LF, without the last one (the framer strips the reply's end). The reply's
  // views point into these strings, so they live as long as the test.
  const auto line = [](std::string kv) { return "\n" + kv + ";" + checksum_of(kv); };
  const std::string pp = "PP\n00P" + line("MODL:UST-20LX") + line("DMIN:20") + line("DMAX:60000") +
                         line("ARES:1440") + line("AMIN:0") + line("AMAX:1080") + line("AFRT:540") +
                         line("SCAN:2400");
  ScipReply reply;
  ASSERT_EQ(parse_reply(pp, reply), ReplyParse::kOk);
  SensorParameters params;
  const auto parsed = parse_parameters(reply, params);
  ASSERT_TRUE(parsed) << parsed.error().message.c_str();
  EXPECT_EQ(params.model, "UST-20LX");
  EXPECT_EQ(params.last_step, 1080u);
  EXPECT_NEAR(params.step_angle_rad(0), -3 * 3.14159265 / 4, 1e-6);
  EXPECT_DOUBLE_EQ(params.scan_period_s(), 0.025);

  const std::string bad_sum = "PP\n00P\nDMIN:20;5";
  ASSERT_EQ(parse_reply(bad_sum, reply), ReplyParse::kOk);
  const auto status = parse_parameters(reply, params);
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.view().find("line 1"), std::string_view::npos);
  const std::string missing = "PP\n00P" + line("DMIN:20");
  ASSERT_EQ(parse_reply(missing, reply), ReplyParse::kOk);
  EXPECT_FALSE(parse_parameters(reply, params));

  const std::string vv = "VV\n00P" + line("VEND:Hokuyo Automatic Co.,Ltd.") + line("SERI:H1510998");
  ASSERT_EQ(parse_reply(vv, reply), ReplyParse::kOk);
  SensorVersion version;
  ASSERT_TRUE(parse_version(reply, version));
  EXPECT_EQ(version.serial, "H1510998");
}

}  // namespace
}  // namespace socnav::drivers::hokuyo
