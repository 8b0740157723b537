// libFuzzer target: the configuration file's text through the loader (the YAML reader, the
// schema's types and ranges, and the cross-checks). Invariant: a configuration that loads
// passes the cross-checks again, and a refusal has a message.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "socnav/firmware/config_file.hpp"
#include "socnav/firmware/config_schema.hpp"

namespace fw = socnav::firmware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);  // the loader wants a C string
  auto loaded = fw::load_config_text(text.c_str(), "fuzz.yaml");
  if (loaded) {
    if (!fw::cross_check(loaded.value()).empty()) std::abort();
  } else if (loaded.error().message.empty()) {
    std::abort();
  }
  return 0;
}
