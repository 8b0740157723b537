#pragma once
// Little-endian values into and out of a byte span, bounds-checked: the flight recording's
// encoding. A writer that runs out of room, or a reader that runs past its end, stops and says so
// once (ok() turns false) instead of writing or reading out of bounds; every later call is a no-op
// that yields zero. Floating-point values travel as their bit patterns, so they come back exactly.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>

namespace socnav::firmware {

class ByteWriter {
 public:
  explicit ByteWriter(std::span<std::uint8_t> out) : out_(out) {}

  void u8(std::uint8_t v) { put(&v, 1); }
  void u16(std::uint16_t v) { little_endian(v, 2); }
  void u32(std::uint32_t v) { little_endian(v, 4); }
  void u64(std::uint64_t v) { little_endian(v, 8); }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void bytes(std::span<const std::uint8_t> b) { put(b.data(), b.size()); }
  // A signed value in 1 to 10 bytes: zigzag, then 7 bits a byte, low first (LEB128). Small
  // values of either sign take one or two bytes.
  void varint(std::int64_t v) {
    std::uint64_t z = (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
    std::uint8_t b[10];
    std::size_t n = 0;
    do {
      b[n] = static_cast<std::uint8_t>(z & 0x7F);
      z >>= 7;
      if (z != 0) b[n] |= 0x80;
      ++n;
    } while (z != 0);
    put(b, n);
  }
  // A length (u32) and the characters.
  void text(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    put(s.data(), s.size());
  }

  bool ok() const { return ok_; }
  std::size_t size() const { return used_; }
  // Where a value written later goes (patch_u32 fills in a length once it is known).
  std::size_t mark() const { return used_; }
  void patch_u32(std::size_t at, std::uint32_t v) {
    if (!ok_ || at + 4 > used_) return;
    for (int k = 0; k < 4; ++k) out_[at + k] = static_cast<std::uint8_t>(v >> (8 * k));
  }

 private:
  void little_endian(std::uint64_t v, int n) {
    std::uint8_t b[8];
    for (int k = 0; k < n; ++k) b[k] = static_cast<std::uint8_t>(v >> (8 * k));
    put(b, static_cast<std::size_t>(n));
  }
  void put(const void* p, std::size_t n) {
    if (!ok_ || n > out_.size() - used_) {
      ok_ = false;
      return;
    }
    if (n > 0) std::memcpy(out_.data() + used_, p, n);
    used_ += n;
  }

  std::span<std::uint8_t> out_;
  std::size_t used_ = 0;
  bool ok_ = true;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> in) : in_(in) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(little_endian(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(little_endian(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(little_endian(4)); }
  std::uint64_t u64() { return little_endian(8); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  float f32() { return std::bit_cast<float>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  std::int64_t varint() {
    std::uint64_t z = 0;
    for (int shift = 0; shift < 70; shift += 7) {
      const std::uint8_t b = u8();
      if (!ok_) return 0;
      z |= std::uint64_t{b & 0x7Fu} << shift;
      if ((b & 0x80) == 0)
        return static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
    }
    ok_ = false;  // more than ten bytes
    return 0;
  }
  // The next `n` bytes in place (empty, and not ok, when fewer remain).
  std::span<const std::uint8_t> bytes(std::size_t n) {
    if (!ok_ || n > remaining()) {
      ok_ = false;
      return {};
    }
    const std::span<const std::uint8_t> b = in_.subspan(used_, n);
    used_ += n;
    return b;
  }
  // A text written by ByteWriter::text, in place; longer than `max_size` is an error.
  std::string_view text(std::size_t max_size) {
    const std::uint32_t n = u32();
    if (n > max_size) {
      ok_ = false;
      return {};
    }
    const std::span<const std::uint8_t> b = bytes(n);
    return {reinterpret_cast<const char*>(b.data()), b.size()};
  }

  bool ok() const { return ok_; }
  bool at_end() const { return used_ == in_.size(); }
  std::size_t remaining() const { return in_.size() - used_; }
  std::size_t position() const { return used_; }

 private:
  std::uint64_t little_endian(int n) {
    const std::span<const std::uint8_t> b = bytes(static_cast<std::size_t>(n));
    std::uint64_t v = 0;
    for (std::size_t k = 0; k < b.size(); ++k) v |= std::uint64_t{b[k]} << (8 * k);
    return v;
  }

  std::span<const std::uint8_t> in_;
  std::size_t used_ = 0;
  bool ok_ = true;
};

}  // namespace socnav::firmware
