#pragma once
// Netpbm grey images (PGM), the image format of ROS map_server maps: binary P5 and plain P2,
// 8- or 16-bit, with comments in the header (http://netpbm.sourceforge.net/doc/pgm.html).
// Decoding happens at initialisation only; the pixels go to a vector the caller owns.
#include <cstdint>
#include <string_view>
#include <vector>

#include "socnav/hal/result.hpp"

namespace socnav::planner {

struct GreyImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t max_value = 255;
  std::vector<std::uint16_t> pixels;  // row-major, the first row at the top, as stored
};

// Decodes the bytes of a PGM file. `name` labels errors. Images larger than max_pixels are
// refused before anything is allocated.
hal::Status decode_pgm(std::string_view bytes, const char* name, std::uint64_t max_pixels,
                       GreyImage& out);

}  // namespace socnav::planner
