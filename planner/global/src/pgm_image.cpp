#include "socnav/planner/pgm_image.hpp"

namespace socnav::planner {
namespace {

using hal::Error;
using hal::ErrorCode;

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}

  // Skips white space and '#' comments (which run to the end of the line).
  void skip_space() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
        ++pos_;
      } else {
        return;
      }
    }
  }

  // A decimal number; false if there is none or it exceeds `limit`.
  bool number(std::uint64_t limit, std::uint64_t& out) {
    skip_space();
    const std::size_t start = pos_;
    std::uint64_t v = 0;
    while (pos_ < bytes_.size() && bytes_[pos_] >= '0' && bytes_[pos_] <= '9') {
      v = v * 10 + static_cast<std::uint64_t>(bytes_[pos_] - '0');
      if (v > limit) return false;
      ++pos_;
    }
    out = v;
    return pos_ > start;
  }

  std::size_t pos() const { return pos_; }
  void advance(std::size_t n) { pos_ += n; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  unsigned char at(std::size_t i) const { return static_cast<unsigned char>(bytes_[pos_ + i]); }
  bool at_space() const {
    if (pos_ >= bytes_.size()) return false;
    const char c = bytes_[pos_];
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
  }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
};

}  // namespace

hal::Status decode_pgm(std::string_view bytes, const char* name, std::uint64_t max_pixels,
                       GreyImage& out) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    if (bytes.size() >= 8 && static_cast<unsigned char>(bytes[0]) == 0x89 && bytes[1] == 'P' &&
        bytes[2] == 'N' && bytes[3] == 'G') {
      return Error::make(ErrorCode::kParseError,
                         "%s: a PNG image; this loader reads PGM (P5 or P2): convert it, "
                         "for example with `convert map.png map.pgm`",
                         name);
    }
    return Error::make(ErrorCode::kParseError, "%s: not a PGM image (no P5 or P2 magic)", name);
  }
  const bool binary = bytes[1] == '5';
  Reader r(bytes);
  r.advance(2);
  std::uint64_t width = 0, height = 0, max_value = 0;
  if (!r.number(1u << 20, width) || !r.number(1u << 20, height) || !r.number(65535, max_value)) {
    return Error::make(ErrorCode::kParseError, "%s: malformed PGM header (width height maxval)",
                       name);
  }
  if (width == 0 || height == 0 || max_value == 0) {
    return Error::make(ErrorCode::kParseError, "%s: PGM header gives %llux%llu pixels, maxval %llu",
                       name, static_cast<unsigned long long>(width),
                       static_cast<unsigned long long>(height),
                       static_cast<unsigned long long>(max_value));
  }
  if (width * height > max_pixels) {
    return Error::make(ErrorCode::kCapacity,
                       "%s: %llux%llu pixels, more than the %llu this map "
                       "loader holds: downsample the image",
                       name, static_cast<unsigned long long>(width),
                       static_cast<unsigned long long>(height),
                       static_cast<unsigned long long>(max_pixels));
  }
  out.width = static_cast<std::uint32_t>(width);
  out.height = static_cast<std::uint32_t>(height);
  out.max_value = static_cast<std::uint32_t>(max_value);
  const std::size_t count = static_cast<std::size_t>(width * height);
  out.pixels.assign(count, 0);

  if (binary) {
    // Exactly one white-space byte separates the header from the raster.
    if (!r.at_space()) {
      return Error::make(ErrorCode::kParseError, "%s: no white space after the PGM header", name);
    }
    r.advance(1);
    const std::size_t bytes_per_pixel = max_value > 255 ? 2 : 1;
    if (r.remaining() < count * bytes_per_pixel) {
      return Error::make(ErrorCode::kParseError,
                         "%s: truncated: %zu bytes of pixels for %llux%llu (%zu needed)", name,
                         r.remaining(), static_cast<unsigned long long>(width),
                         static_cast<unsigned long long>(height), count * bytes_per_pixel);
    }
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint16_t v = bytes_per_pixel == 2
                                  ? static_cast<std::uint16_t>(r.at(2 * i) << 8 | r.at(2 * i + 1))
                                  : r.at(i);
      if (v > max_value) {
        return Error::make(ErrorCode::kParseError, "%s: pixel %zu is %u, above maxval %llu", name,
                           i, v, static_cast<unsigned long long>(max_value));
      }
      out.pixels[i] = v;
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      std::uint64_t v = 0;
      if (!r.number(max_value, v)) {
        return Error::make(ErrorCode::kParseError,
                           "%s: plain PGM pixel %zu is missing or above maxval %llu", name, i,
                           static_cast<unsigned long long>(max_value));
      }
      out.pixels[i] = static_cast<std::uint16_t>(v);
    }
  }
  return hal::Status::success();
}

}  // namespace socnav::planner
