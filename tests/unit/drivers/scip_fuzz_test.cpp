// Randomised inputs for everything that parses sensor bytes: the framer, the reply splitter, the
// scan decoder and the info parsers. Seeded, bounded; run under ASan/UBSan by the host-asan
// preset, where any out-of-bounds read or overflow fails the test.
#include <gtest/gtest.h>

#include <string>

#include "socnav/drivers/hokuyo/reply_framer.hpp"
#include "socnav/drivers/hokuyo/scip_codec.hpp"
#include "socnav/drivers/hokuyo/scip_reply.hpp"
#include "socnav/drivers/hokuyo/scip_scan.hpp"
#include "socnav/drivers/hokuyo/sensor_info.hpp"
#include "socnav/hal/random.hpp"

namespace socnav::drivers::hokuyo {
namespace {

// A valid MD data reply of `values` steps, to mutate.
std::string valid_scan_reply(std::uint32_t values) {
  std::string data;
  for (std::uint32_t i = 0; i < values; ++i) {
    char v[3];
    encode_value(500 + i, 3, v);
    data.append(v, 3);
  }
  char echo[32];
  std::snprintf(echo, sizeof echo, "MD0000%04u01000\n99b\n00?Xg\n", values - 1);
  std::string reply = echo;
  for (std::size_t at = 0; at < data.size(); at += 64) {
    const std::string line = data.substr(at, 64);
    reply += line + checksum_of(line) + "\n";
  }
  return reply + "\n";
}

// Feeds bytes through the whole parsing path; returns how many scans decoded, and counts those
// that decoded to values other than the valid reply's (500 + i mm at step i) in `misread`.
int parse_everything(ReplyFramer& framer, std::string_view bytes, int& misread) {
  int decoded = 0;
  framer.append(bytes);
  std::string_view block;
  while (framer.next(block)) {
    ScipReply reply;
    if (parse_reply(block, reply) != ReplyParse::kOk) continue;
    ScanEcho echo;
    if (parse_scan_echo(reply.echo, echo)) {
      DecodedScan scan;
      std::uint32_t bad = 0;
      if (decode_scan(reply, echo.request, scan, bad) == ScanDecode::kOk) {
        ++decoded;
        bool same = scan.count == 181;
        for (std::uint32_t i = 0; i < scan.count && same; ++i) same = scan.range_mm[i] == 500 + i;
        misread += same ? 0 : 1;
      }
    }
    SensorParameters params;
    SensorVersion version;
    SensorState state;
    (void)parse_parameters(reply, params);
    (void)parse_version(reply, version);
    (void)parse_state(reply, state);
  }
  return decoded;
}

TEST(ScipFuzz, RandomBytesNeverBreakTheParsers) {
  hal::Random rng(2024);
  ReplyFramer framer;
  std::string bytes;
  for (int input = 0; input < 3000; ++input) {
    bytes.resize(rng.below(600));
    for (char& c : bytes) {
      // Mostly the protocol's own alphabet and line feeds, so inputs reach deep into the parsers.
      const std::uint32_t kind = rng.below(10);
      c = kind == 0  ? '\n'
          : kind < 8 ? static_cast<char>(0x30 + rng.below(0x40))
                     : static_cast<char>(rng.below(256));
    }
    int misread = 0;
    (void)parse_everything(framer, bytes, misread);
  }
  SUCCEED();  // the check is the sanitizers' and the absence of a crash
}

TEST(ScipFuzz, MutatedScansAreAlmostAlwaysRejected) {
  hal::Random rng(7);
  ReplyFramer framer;
  const std::string valid = valid_scan_reply(181);
  int misread = 0;
  ASSERT_EQ(parse_everything(framer, valid, misread), 1);
  ASSERT_EQ(misread, 0);
  int rejected = 0;
  for (int input = 0; input < 5000; ++input) {
    std::string mutated = valid;
    const std::uint32_t edits = 1 + rng.below(4);
    for (std::uint32_t e = 0; e < edits; ++e) {
      const std::size_t at = rng.below(static_cast<std::uint32_t>(mutated.size() - 2));
      switch (rng.below(3)) {
        case 0:
          mutated[at] = static_cast<char>(rng.below(256));
          break;  // flip
        case 1:
          mutated.erase(at, 1 + rng.below(8));
          break;  // drop bytes
        default:
          mutated.insert(at, 1, static_cast<char>(0x30 + rng.below(0x40)));
      }
    }
    mutated += "\n\n";  // resynchronise the framer whatever the mutation did
    rejected += parse_everything(framer, mutated, misread) == 0;
  }
  // A 6-bit line checksum misses about one corruption in 64 that keeps every character in the
  // encoding; the echo, lengths and alphabet checks catch most of the rest.
  EXPECT_GT(rejected, 4500);
  EXPECT_LT(misread, 50) << "of 5000 mutated scans";
  EXPECT_EQ(framer.buffered(), 0u);
}

}  // namespace
}  // namespace socnav::drivers::hokuyo
