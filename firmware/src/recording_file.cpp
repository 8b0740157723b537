#include "socnav/firmware/recording_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "socnav/firmware/byte_codec.hpp"
#include "socnav/firmware/config_schema.hpp"
#include "socnav/firmware/firmware.hpp"
#include "socnav/firmware/recorded_values.hpp"

namespace socnav::firmware {
namespace {

// Writes each field with its path and kind, so that a reader can tell a schema that changed.
class ConfigWriter final : public ConfigVisitor {
 public:
  explicit ConfigWriter(ByteWriter& out) : out_(out) {}
  std::uint32_t fields = 0;

  void u32(std::string_view path, std::uint32_t& value, std::uint32_t, std::uint32_t,
           const char*) override {
    head(path, ConfigValueKind::kU32);
    out_.u32(value);
  }
  void f64(std::string_view path, double& value, double, double, const char*) override {
    head(path, ConfigValueKind::kF64);
    out_.f64(value);
  }
  void boolean(std::string_view path, bool& value, const char*) override {
    head(path, ConfigValueKind::kBool);
    out_.u8(value ? 1 : 0);
  }
  void text(std::string_view path, ConfigText& value, const char*) override {
    head(path, ConfigValueKind::kText);
    out_.text(value.view());
  }
  void choice(std::string_view path, std::uint32_t& index, std::span<const std::string_view>,
              const char*) override {
    head(path, ConfigValueKind::kChoice);
    out_.u32(index);
  }

 private:
  void head(std::string_view path, ConfigValueKind kind) {
    out_.text(path);
    out_.u8(static_cast<std::uint8_t>(kind));
    ++fields;
  }
  ByteWriter& out_;
};

// Reads the fields back in this build's order; the first one that does not match (another path
// or kind, a value out of its range) is the error.
class ConfigReader final : public ConfigVisitor {
 public:
  explicit ConfigReader(ByteReader& in, std::uint32_t fields) : in_(in), left_(fields) {}
  hal::FixedString<256> problem;

  void u32(std::string_view path, std::uint32_t& value, std::uint32_t min, std::uint32_t max,
           const char*) override {
    if (!head(path, ConfigValueKind::kU32)) return;
    const std::uint32_t v = in_.u32();
    if (v < min || v > max) return fail(path, "out of its range");
    value = v;
  }
  void f64(std::string_view path, double& value, double min, double max, const char*) override {
    if (!head(path, ConfigValueKind::kF64)) return;
    const double v = in_.f64();
    if (!(v >= min && v <= max)) return fail(path, "out of its range");
    value = v;
  }
  void boolean(std::string_view path, bool& value, const char*) override {
    if (!head(path, ConfigValueKind::kBool)) return;
    value = in_.u8() != 0;
  }
  void text(std::string_view path, ConfigText& value, const char*) override {
    if (!head(path, ConfigValueKind::kText)) return;
    const std::string_view v = in_.text(ConfigText::capacity() - 1);
    if (!in_.ok()) return fail(path, "longer than the field holds");
    value.assign(v);
  }
  void choice(std::string_view path, std::uint32_t& index, std::span<const std::string_view> names,
              const char*) override {
    if (!head(path, ConfigValueKind::kChoice)) return;
    const std::uint32_t v = in_.u32();
    if (v >= names.size()) return fail(path, "not one of its choices");
    index = v;
  }
  bool all_read() const { return left_ == 0; }

 private:
  bool head(std::string_view path, ConfigValueKind kind) {
    if (!problem.empty()) return false;
    if (left_ == 0) {
      fail(path, "missing: the recording has fewer fields than this build");
      return false;
    }
    --left_;
    const std::string_view recorded = in_.text(256);
    const auto recorded_kind = static_cast<ConfigValueKind>(in_.u8());
    if (!in_.ok()) {
      fail(path, "cut short");
      return false;
    }
    if (recorded != path || recorded_kind != kind) {
      problem.format(
          "configuration field '%.*s' is recorded where this build has '%.*s': the "
          "recording is from another version",
          static_cast<int>(recorded.size()), recorded.data(), static_cast<int>(path.size()),
          path.data());
      return false;
    }
    return true;
  }
  void fail(std::string_view path, const char* what) {
    if (problem.empty()) {
      problem.format("configuration field '%.*s': %s", static_cast<int>(path.size()), path.data(),
                     what);
    }
  }
  ByteReader& in_;
  std::uint32_t left_;
};

std::size_t map_bytes(const planner::ObstacleMap& map) {
  return std::size_t{map.width()} * map.height();
}

// Writes the parts one after another to a temporary beside `path`, then renames it over `path`.
hal::Status write_all(const char* path, std::span<const std::span<const std::uint8_t>> parts) {
  hal::FixedString<1024> temporary;
  temporary.format("%s.part", path);
  if (temporary.size() != std::strlen(path) + 5) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument, "%s: the path is too long", path);
  }
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) {
    return hal::Error::make(hal::ErrorCode::kIo, "%s: cannot write: %s", temporary.c_str(),
                            std::strerror(errno));
  }
  for (const std::span<const std::uint8_t> bytes : parts) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int e = errno;
        ::close(fd);
        ::unlink(temporary.c_str());
        return hal::Error::make(hal::ErrorCode::kIo, "%s: write failed: %s", temporary.c_str(),
                                std::strerror(e));
      }
      done += static_cast<std::size_t>(n);
    }
  }
  if (::close(fd) != 0 || std::rename(temporary.c_str(), path) != 0) {
    const int e = errno;
    ::unlink(temporary.c_str());
    return hal::Error::make(hal::ErrorCode::kIo, "%s: cannot replace: %s", path, std::strerror(e));
  }
  return hal::Status::success();
}

}  // namespace

RingState ring_state(const FlightRecorder& recorder) {
  RingState r;
  if (recorder.starts_at_run()) r.flags |= kStartsAtRun;
  if (recorder.frames_truncated() > 0) r.flags |= kHasTruncatedFrame;
  r.frames_dropped = recorder.frames_dropped();
  r.unframed_events = recorder.unframed_events();
  r.frames = static_cast<std::uint32_t>(recorder.frames());
  return r;
}

std::vector<std::uint8_t> encode_run_description(const Firmware& firmware) {
  const planner::ObstacleMap& map = firmware.navigation().map();
  const bool has_map = firmware.navigation().state() != planner::NavigationState::kNoMap;
  std::vector<std::uint8_t> buffer(64 * 1024 + (has_map ? map_bytes(map) : 0));
  ByteWriter out(buffer);
  const std::size_t count_at = out.mark();
  out.u32(0);
  Config config = firmware.config();
  ConfigWriter fields(out);
  visit_config(config, fields);
  out.patch_u32(count_at, fields.fields);

  out.u32(has_map ? map.width() : 0);
  out.u32(has_map ? map.height() : 0);
  out.f64(map.resolution_m());
  out.f64(map.origin_x_m());
  out.f64(map.origin_y_m());
  if (has_map) {
    for (std::uint32_t j = 0; j < map.height(); ++j) {
      for (std::uint32_t i = 0; i < map.width(); ++i) {
        out.u8(static_cast<std::uint8_t>(map.state(i, j)));
      }
    }
  }

  const RobotIo& io = firmware.devices();
  std::uint8_t devices = 0;
  if (io.camera != nullptr) devices |= kHasCamera;
  if (io.people != nullptr) devices |= kHasPeople;
  if (io.command != nullptr) devices |= kHasCommand;
  out.u8(devices);
  out.u8(io.command == nullptr || io.command->loopback_only() ? 1 : 0);
  encode(out, io.camera != nullptr ? io.camera->intrinsics() : hal::CameraIntrinsics{});
  buffer.resize(out.ok() ? out.size() : 0);  // 64 kB holds every configuration field
  return buffer;
}

hal::Status write_recording_file(const char* path, const RingState& ring,
                                 std::span<const std::uint8_t> description,
                                 std::span<const std::uint8_t> frames) {
  if (description.empty()) {
    return hal::Error::make(hal::ErrorCode::kCapacity, "%s: the run's description did not encode",
                            path);
  }
  std::uint8_t header[sizeof kRecordingMagic + 4 + 4 + 8 + 8];
  ByteWriter h(header);
  h.bytes({reinterpret_cast<const std::uint8_t*>(kRecordingMagic), sizeof kRecordingMagic});
  h.u32(kRecordingVersion);
  h.u32(ring.flags);
  h.u64(ring.frames_dropped);
  h.u64(ring.unframed_events);
  std::uint8_t count[4];
  ByteWriter c(count);
  c.u32(ring.frames);
  const std::span<const std::uint8_t> parts[] = {header, description, count, frames};
  return write_all(path, parts);
}

hal::Status write_recording(const char* path, const Firmware& firmware) {
  const FlightRecorder& recorder = firmware.recorder();
  if (!recorder.enabled()) {
    return hal::Error::make(hal::ErrorCode::kUnavailable,
                            "%s: the flight recorder is off (recorder.seconds: 0)", path);
  }
  const std::vector<std::uint8_t> description = encode_run_description(firmware);
  std::vector<std::uint8_t> frames(recorder.used_bytes());
  recorder.copy_frames(frames);
  return write_recording_file(path, ring_state(recorder), description, frames);
}

hal::Status read_recording(const char* path, Recording& out) {
  std::FILE* in = std::fopen(path, "rb");
  if (in == nullptr) {
    return hal::Error::make(hal::ErrorCode::kIo, "%s: cannot open: %s", path, std::strerror(errno));
  }
  std::vector<std::uint8_t> bytes;
  std::uint8_t chunk[65536];
  std::size_t n;
  while ((n = std::fread(chunk, 1, sizeof chunk, in)) > 0)
    bytes.insert(bytes.end(), chunk, chunk + n);
  const bool failed = std::ferror(in) != 0;
  std::fclose(in);
  if (failed) return hal::Error::make(hal::ErrorCode::kIo, "%s: read failed", path);
  hal::Status parsed = parse_recording(std::move(bytes), out);
  if (!parsed) {
    return hal::Error::make(parsed.error().code, "%s: %s", path, parsed.error().message.c_str());
  }
  return parsed;
}

hal::Status parse_recording(std::vector<std::uint8_t> bytes, Recording& out) {
  out = Recording{};
  out.bytes = std::move(bytes);
  ByteReader in(out.bytes);
  const auto broken = [&in](const char* what) {
    return hal::Error::make(hal::ErrorCode::kParseError,
                            "not a readable flight recording: %s (at byte %zu)", what,
                            in.position());
  };
  const std::span<const std::uint8_t> magic = in.bytes(sizeof kRecordingMagic);
  if (!in.ok() || std::memcmp(magic.data(), kRecordingMagic, sizeof kRecordingMagic) != 0) {
    return broken("no SNFLIGHT magic");
  }
  const std::uint32_t version = in.u32();
  if (version != kRecordingVersion) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "flight recording version %u; this build reads version %u", version,
                            kRecordingVersion);
  }
  out.flags = in.u32();
  out.frames_dropped = in.u64();
  out.unframed_events = in.u64();

  const std::uint32_t fields = in.u32();
  if (!in.ok()) return broken("the header is cut short");
  ConfigReader config(in, fields);
  visit_config(out.config, config);
  if (!config.problem.empty()) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument, "%s", config.problem.c_str());
  }
  if (!config.all_read()) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "the recording has configuration fields this build does not know: it "
                            "is from another version");
  }

  RecordedMap& map = out.map;
  map.width = in.u32();
  map.height = in.u32();
  map.resolution_m = in.f64();
  map.origin_x_m = in.f64();
  map.origin_y_m = in.f64();
  if (!in.ok()) return broken("the map's header is cut short");
  if (map.width > planner::ObstacleMap::kMaxSide || map.height > planner::ObstacleMap::kMaxSide) {
    return broken("the map is larger than any the planner holds");
  }
  const std::span<const std::uint8_t> states = in.bytes(std::size_t{map.width} * map.height);
  if (!in.ok()) return broken("the map is cut short");
  map.states.assign(states.begin(), states.end());

  out.devices = in.u8();
  out.command_loopback_only = in.u8() != 0;
  out.intrinsics = decode_intrinsics(in);
  const std::uint32_t frames = in.u32();
  if (!in.ok()) return broken("the device list is cut short");
  if (frames > in.remaining() / 6) return broken("more frames than bytes to hold them");
  out.frames.reserve(frames);
  for (std::uint32_t k = 0; k < frames; ++k) {
    RecordedFrame f;
    const std::uint8_t kind = in.u8();
    f.flags = in.u8();
    const std::uint32_t size = in.u32();
    f.payload = in.bytes(size);
    if (!in.ok()) return broken("a frame is cut short");
    if (kind != static_cast<std::uint8_t>(FrameKind::kRunStart) &&
        kind != static_cast<std::uint8_t>(FrameKind::kCycle)) {
      return broken("a frame of unknown kind");
    }
    f.kind = static_cast<FrameKind>(kind);
    out.frames.push_back(f);
  }
  if (!in.at_end()) return broken("bytes after the last frame");
  return hal::Status::success();
}

}  // namespace socnav::firmware
