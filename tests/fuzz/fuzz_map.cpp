// libFuzzer target: a ROS map_server map, YAML metadata or PGM image, as the loader reads them
// (the first byte picks which). Invariants: a decoded image holds width x height pixels, each
// within its maximum, and no more than the limit; parsed metadata has a resolution above zero.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "socnav/planner/map_metadata.hpp"
#include "socnav/planner/pgm_image.hpp"

namespace planner = socnav::planner;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 0) {
    auto meta = planner::parse_map_metadata(bytes, "fuzz.yaml");
    if (meta && !(meta.value().resolution_m > 0.0)) std::abort();
    return 0;
  }
  constexpr std::uint64_t kMaxPixels = 1u << 20;
  planner::GreyImage image;
  if (planner::decode_pgm(bytes, "fuzz.pgm", kMaxPixels, image)) {
    const std::uint64_t n = std::uint64_t{image.width} * image.height;
    if (n > kMaxPixels || image.pixels.size() != n) std::abort();
    for (std::uint16_t p : image.pixels) {
      if (p > image.max_value) std::abort();
    }
  }
  return 0;
}
