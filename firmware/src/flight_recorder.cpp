#include "socnav/firmware/flight_recorder.hpp"

#include <algorithm>
#include <cstring>
#include <new>

namespace socnav::firmware {

hal::Status FlightRecorder::init(std::size_t ring_bytes) {
  ring_.reset();
  ring_bytes_ = 0;
  if (ring_bytes > 0) {
    if (ring_bytes < kMaxFrameBytes + kFrameHeaderBytes) {
      return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                              "flight recorder: a ring of %zu bytes cannot hold one frame",
                              ring_bytes);
    }
    ring_.reset(new (std::nothrow) std::uint8_t[ring_bytes]());
    if (!ring_) {
      return hal::Error::make(hal::ErrorCode::kCapacity,
                              "flight recorder: no memory for a ring of %zu MB (recorder.seconds)",
                              ring_bytes >> 20);
    }
    ring_bytes_ = ring_bytes;
  }
  head_ = tail_ = used_ = 0;
  frames_ = frames_dropped_ = frames_truncated_ = unframed_events_ = 0;
  largest_frame_ = 0;
  run_start_kept_ = false;
  open_ = false;
  return hal::Status::success();
}

void FlightRecorder::begin_run(const MapPose& initial_pose) {
  if (!enabled()) return;
  head_ = tail_ = used_ = 0;
  frames_ = frames_dropped_ = 0;
  largest_frame_ = 0;
  run_start_kept_ = true;
  open(FrameKind::kRunStart);
  writer_.f64(initial_pose.x_m);
  writer_.f64(initial_pose.y_m);
  writer_.f64(initial_pose.yaw_rad);
}

void FlightRecorder::begin_cycle(std::uint64_t cycle, hal::TimeNs scheduled_start_ns) {
  if (!enabled()) return;
  commit();
  open(FrameKind::kCycle);
  writer_.u64(cycle);
  writer_.i64(scheduled_start_ns);
}

void FlightRecorder::end_cycle(const CycleDecision& decision) {
  if (!open_) return;
  writer_.u8(static_cast<std::uint8_t>(EventTag::kDecision));
  encode(writer_, decision);
  commit();
}

ByteWriter* FlightRecorder::event(EventTag tag) {
  if (!open_) {
    if (enabled()) ++unframed_events_;
    return nullptr;
  }
  writer_.u8(static_cast<std::uint8_t>(tag));
  return &writer_;
}

void FlightRecorder::clock_reading(EventTag clock, hal::TimeNs reading_ns) {
  ByteWriter* w = event(clock);
  if (w == nullptr) return;
  hal::TimeNs& last = clocks_.of(clock);
  w->varint(reading_ns - last);
  last = reading_ns;
}

void FlightRecorder::open(FrameKind kind) {
  writer_ = ByteWriter(staging_);
  clocks_ = ClockSteps{};
  kind_ = kind;
  open_ = true;
}

void FlightRecorder::commit() {
  if (!open_) return;
  open_ = false;
  const bool truncated = !writer_.ok();
  const std::size_t payload = writer_.size();
  if (truncated) ++frames_truncated_;
  largest_frame_ = std::max(largest_frame_, payload);
  const std::size_t need = kFrameHeaderBytes + payload;
  while (ring_bytes_ - used_ < need) drop_oldest();
  const std::uint8_t header[kFrameHeaderBytes] = {
      static_cast<std::uint8_t>(kind_),
      static_cast<std::uint8_t>(truncated ? kFrameTruncated : 0),
      static_cast<std::uint8_t>(payload),
      static_cast<std::uint8_t>(payload >> 8),
      static_cast<std::uint8_t>(payload >> 16),
      static_cast<std::uint8_t>(payload >> 24)};
  ring_write(head_, header, kFrameHeaderBytes);
  ring_write((head_ + kFrameHeaderBytes) % ring_bytes_, staging_.data(), payload);
  head_ = (head_ + need) % ring_bytes_;
  used_ += need;
  ++frames_;
}

void FlightRecorder::drop_oldest() {
  std::uint8_t header[kFrameHeaderBytes];
  ring_read(tail_, header, kFrameHeaderBytes);
  const std::size_t payload = std::size_t{header[2]} | std::size_t{header[3]} << 8 |
                              std::size_t{header[4]} << 16 | std::size_t{header[5]} << 24;
  if (header[0] == static_cast<std::uint8_t>(FrameKind::kRunStart)) run_start_kept_ = false;
  const std::size_t n = kFrameHeaderBytes + payload;
  tail_ = (tail_ + n) % ring_bytes_;
  used_ -= n;
  --frames_;
  ++frames_dropped_;
}

void FlightRecorder::ring_write(std::size_t at, const std::uint8_t* p, std::size_t n) {
  const std::size_t first = std::min(n, ring_bytes_ - at);
  std::memcpy(ring_.get() + at, p, first);
  if (n > first) std::memcpy(ring_.get(), p + first, n - first);
}

void FlightRecorder::ring_read(std::size_t at, std::uint8_t* p, std::size_t n) const {
  const std::size_t first = std::min(n, ring_bytes_ - at);
  std::memcpy(p, ring_.get() + at, first);
  if (n > first) std::memcpy(p + first, ring_.get(), n - first);
}

std::size_t FlightRecorder::copy_frames(std::span<std::uint8_t> out) const {
  if (out.size() < used_ || used_ == 0) return 0;
  ring_read(tail_, out.data(), used_);
  return used_;
}

}  // namespace socnav::firmware
