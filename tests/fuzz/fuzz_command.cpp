// libFuzzer target: one command-channel line through the parser. Invariant: a line that parses
// names a known command, and its secret fits the field; a refusal says why.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "socnav/firmware/command.hpp"

namespace fw = socnav::firmware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fw::Command command;
  const fw::CommandParse parse =
      fw::parse_command({reinterpret_cast<const char*>(data), size}, command);
  if (parse.ok()) {
    if (std::string_view(fw::to_string(command.kind)).empty()) std::abort();
    if (command.secret.size() > 64) std::abort();
  } else if (parse.message.empty()) {
    std::abort();
  }
  return 0;
}
