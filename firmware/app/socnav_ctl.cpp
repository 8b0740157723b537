// socnav_ctl: the operator's client of the command channel of socnav_fw and socnav_sim. Sends one
// command as a JSON line over UDP and prints the reply; `watch` prints the telemetry as it comes.
// Exit status: 0 the reply is not an error, 1 it is, 2 bad command line, 3 no reply in time.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "cli.hpp"
#include "socnav/drivers/net/ipv4.hpp"
#include "socnav/drivers/udp/udp_command_link.hpp"
#include "socnav/hal/clock.hpp"
#include "socnav/hal/fixed_string.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace hal = socnav::hal;
namespace udp = socnav::drivers::udp;

constexpr int kExitErrorReply = 1;
constexpr int kExitUsage = 2;
constexpr int kExitNoReply = 3;

constexpr CliOption kOptions[] = {
    {"connect", "HOST:PORT", "the program's command channel (UDP); required"},
    {"secret", "S", "the channel's shared secret (command.secret), when it has one"},
    {"timeout-ms", "MS", "how long to wait for a reply (default 2000)"},
    {"count", "N", "watch: stop after N telemetry messages (default: until Ctrl-C)"},
};

constexpr const char* kCommands =
    "commands: goal X Y [YAW] | cancel | stop | resume | status | set_pose X Y [YAW] | watch | "
    "record | localise | "
    "send LINE";

volatile std::sig_atomic_t g_stop = 0;
void request_stop(int) {
  g_stop = 1;
}

bool parse_endpoint(const char* text, hal::LinkPeer& peer) {
  namespace net = socnav::drivers::net;
  std::string_view host;
  return net::parse_ipv4_endpoint(text, host, peer.port) && peer.port != 0 &&
         net::parse_ipv4(host, peer.address);
}

bool parse_number(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0';
}

// The command line's words as one JSON line, with the secret when there is one.
bool build_line(int argc, char** argv, const char* secret, hal::FixedString<8192>& line) {
  const std::string_view cmd = argv[0];
  hal::FixedString<160> secret_field;
  if (secret != nullptr) {
    for (const char* c = secret; *c != '\0'; ++c) {
      if (*c == '"' || *c == '\\' || static_cast<unsigned char>(*c) < 0x20) {
        std::fprintf(
            stderr,
            "socnav_ctl: --secret: quotes, backslashes and control characters are not allowed\n");
        return false;
      }
    }
    secret_field.format(",\"secret\":\"%s\"", secret);
  }
  if (cmd == "goal" || cmd == "set_pose") {
    double x = 0.0, y = 0.0, yaw = 0.0;
    if ((argc != 3 && argc != 4) || !parse_number(argv[1], x) || !parse_number(argv[2], y) ||
        (argc == 4 && !parse_number(argv[3], yaw))) {
      std::fprintf(stderr, "socnav_ctl: %s X Y [YAW]: metres and radians, in the map frame\n",
                   argv[0]);
      return false;
    }
    if (argc == 4) {
      line.format("{\"cmd\":\"%s\",\"x\":%.17g,\"y\":%.17g,\"yaw\":%.17g%s}", argv[0], x, y, yaw,
                  secret_field.c_str());
    } else {
      line.format("{\"cmd\":\"%s\",\"x\":%.17g,\"y\":%.17g%s}", argv[0], x, y,
                  secret_field.c_str());
    }
    return true;
  }
  for (const char* simple : {"cancel", "stop", "resume", "status", "watch", "record", "localise"}) {
    if (cmd != simple) continue;
    if (argc != 1) {
      std::fprintf(stderr, "socnav_ctl: %s takes no arguments\n", argv[0]);
      return false;
    }
    line.format("{\"cmd\":\"%s\"%s}", argv[0], secret_field.c_str());
    return true;
  }
  if (cmd == "send") {
    if (argc != 2) {
      std::fprintf(stderr, "socnav_ctl: send LINE: one argument, the raw line\n");
      return false;
    }
    line.assign(argv[1]);
    return true;
  }
  std::fprintf(stderr, "socnav_ctl: unknown command '%s' (%s)\n", argv[0], kCommands);
  return false;
}

// Waits for a message from `peer`; prints it. Returns false on timeout.
bool await_message(udp::UdpCommandLink& link, const hal::LinkPeer& peer, hal::TimeNs timeout_ns,
                   hal::FixedString<8192>& out) {
  const hal::MonotonicClock clock;
  const hal::TimeNs give_up = clock.now_ns() + timeout_ns;
  static char buffer[8192];
  while (!g_stop && clock.now_ns() < give_up) {
    std::size_t length = 0;
    hal::LinkPeer from;
    const hal::LinkReceive got = link.receive(buffer, length, from);
    if (got != hal::LinkReceive::kNone && from == peer) {
      out.assign(std::string_view(buffer, length));
      return true;
    }
    if (got == hal::LinkReceive::kNone)
      hal::sleep_until_monotonic_ns(clock.now_ns() + hal::kNsPerMs);
  }
  return false;
}

bool is_error_reply(std::string_view reply) {
  return reply.rfind("{\"ok\":true", 0) != 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Options first, then the command's words.
  int first_word = 1;
  while (first_word < argc && std::strncmp(argv[first_word], "--", 2) == 0) {
    const std::string_view arg = argv[first_word];
    const bool takes_value = arg.find('=') == arg.npos && arg != "--help";
    first_word += takes_value ? 2 : 1;
  }
  if (first_word > argc) first_word = argc;
  Cli cli("socnav_ctl", "Sends a command to socnav_fw or socnav_sim over their command channel.",
          kOptions);
  if (!cli.parse(first_word, argv)) {
    if (cli.help_shown()) std::printf("\n%s\n", kCommands);
    return cli.help_shown() ? 0 : kExitUsage;
  }
  const char* endpoint = cli.text("connect", nullptr);
  hal::LinkPeer peer;
  if (endpoint == nullptr || !parse_endpoint(endpoint, peer)) {
    std::fprintf(stderr,
                 "socnav_ctl: --connect HOST:PORT is required (an IPv4 address and port)\n");
    return kExitUsage;
  }
  std::uint64_t timeout_ms = 0, count = 0;
  if (!cli.number("timeout-ms", 2000, 1, 600'000, timeout_ms) ||
      !cli.number("count", 0, 1, UINT32_MAX, count)) {
    return kExitUsage;
  }
  if (first_word >= argc) {
    std::fprintf(stderr, "socnav_ctl: no command (%s)\n", kCommands);
    return kExitUsage;
  }
  static hal::FixedString<8192> line;
  if (!build_line(argc - first_word, argv + first_word, cli.text("secret", nullptr), line)) {
    return kExitUsage;
  }

  udp::UdpCommandLink link;
  if (auto opened = link.open("0.0.0.0", 0); !opened) {
    std::fprintf(stderr, "socnav_ctl: %s\n", opened.error().message.c_str());
    return kExitNoReply;
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const hal::TimeNs timeout_ns = static_cast<hal::TimeNs>(timeout_ms) * hal::kNsPerMs;
  const bool watching = std::string_view(argv[first_word]) == "watch";
  static hal::FixedString<8192> reply;
  if (!link.send(peer, {line.c_str(), line.size()}) ||
      !await_message(link, peer, timeout_ns, reply)) {
    std::fprintf(stderr, "socnav_ctl: no reply from %s within %llu ms\n", endpoint,
                 static_cast<unsigned long long>(timeout_ms));
    return kExitNoReply;
  }
  std::fputs(reply.c_str(), stdout);
  if (is_error_reply(reply.view())) return kExitErrorReply;
  if (!watching) return 0;

  // Telemetry until told to stop; the lease is renewed well before it runs out.
  const hal::MonotonicClock clock;
  hal::TimeNs renew_at = clock.now_ns() + 3 * hal::kNsPerS;
  for (std::uint64_t seen = 0; !g_stop && (count == 0 || seen < count);) {
    if (clock.now_ns() >= renew_at) {
      (void)link.send(peer, {line.c_str(), line.size()});
      renew_at = clock.now_ns() + 3 * hal::kNsPerS;
    }
    if (!await_message(link, peer, timeout_ns + 3 * hal::kNsPerS, reply)) {
      std::fprintf(stderr, "socnav_ctl: telemetry stopped\n");
      return kExitNoReply;
    }
    if (reply.view().find("\"type\":\"telemetry\"") == std::string_view::npos)
      continue;  // renewals
    std::fputs(reply.c_str(), stdout);
    std::fflush(stdout);
    ++seen;
  }
  return 0;
}
