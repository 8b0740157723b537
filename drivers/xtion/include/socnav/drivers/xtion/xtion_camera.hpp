#pragma once
// The Asus Xtion (or any OpenNI2 device, or an .oni recording) as a hal::RgbdCamera. open() sets
// depth and colour to 640 x 480 at 30 Hz where the device allows it, registers depth to colour
// where it can (checked with isImageRegistrationModeSupported first) and syncs the two streams.
// OpenNI2 is read on the driver's own thread (waitForAnyStream, then readFrame, which allocate:
// never on the loop's thread): it keeps the newest depth and colour and publishes a pair once both
// are newer than the last, into a triple buffer. read_latest() never blocks and makes no OpenNI2
// call: it takes the newest published pair, if there is one it has not returned. A device that
// delivers nothing for `stall_timeout_ms` is reported stale; its health is what the supervisor
// reads.
// Intrinsics come from the streams' fields of view, with the Xtion's (58 x 45 degrees) when the
// device reports none. Built with SOCNAV_WITH_OPENNI2 only.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include "socnav/hal/clock.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/hal/rgbd_camera.hpp"
#include "socnav/hal/triple_buffer.hpp"

namespace socnav::drivers::xtion {

struct XtionConfig {
  // An OpenNI2 device URI ("" for the first device found; "Dummy" for OpenNI2's test device), or
  // the path of an .oni recording.
  const char* uri = "";
  std::uint32_t stall_timeout_ms = 500;
};

class XtionCamera final : public hal::RgbdCamera {
 public:
  // Opens and starts the device, or says what failed (no device, a bad path, a stream that
  // would not start).
  static hal::Result<std::unique_ptr<XtionCamera>> open(const XtionConfig& config,
                                                        const hal::Clock& clock);
  ~XtionCamera() override;
  XtionCamera(const XtionCamera&) = delete;
  XtionCamera& operator=(const XtionCamera&) = delete;

  hal::ReadResult read_latest(hal::RgbdFrame& out) override;
  hal::CameraIntrinsics intrinsics() const override { return intrinsics_; }
  hal::DeviceHealth health() const override { return health_; }

  bool registered() const { return registered_; }
  // Frames taken from each stream, and pairs handed to the loop.
  std::uint64_t depth_frames() const { return depth_frames_.load(); }
  std::uint64_t colour_frames() const { return colour_frames_.load(); }
  std::uint64_t pairs() const { return pairs_; }
  // Stops the reader and the streams and closes the device (also done by the destructor).
  void close();

 private:
  struct Device;  // OpenNI2's objects, kept out of this header
  // One published pair.
  struct Slot {
    std::array<std::uint16_t, hal::RgbdFrame::kMaxPixels> depth{};
    std::array<std::uint8_t, hal::RgbdFrame::kMaxPixels * 3> rgb{};
    hal::TimeNs stamp_ns = 0;
  };

  explicit XtionCamera(const hal::Clock& clock);
  void read_device();  // the reader thread
  void take_frame(int stream);
  void publish_if_paired();

  const hal::Clock& clock_;
  std::unique_ptr<Device> device_;
  XtionConfig config_;
  hal::CameraIntrinsics intrinsics_;
  bool registered_ = false;
  bool closed_ = false;
  std::uint16_t width_ = 0;
  std::uint16_t height_ = 0;
  std::thread reader_;
  std::atomic<bool> stop_{false};
  // The reader's: the newest frame of each stream, copied out of OpenNI2's buffers.
  std::array<std::uint16_t, hal::RgbdFrame::kMaxPixels> depth_{};
  std::array<std::uint8_t, hal::RgbdFrame::kMaxPixels * 3> colour_{};
  hal::TimeNs depth_stamp_ns_ = -1;
  hal::TimeNs colour_stamp_ns_ = -1;
  hal::TimeNs published_ns_ = -1;
  // The reader publishes pairs, the loop takes the newest; neither waits for the other.
  hal::TripleBuffer<Slot> pairs_buffer_;
  // Shared counters and the stall clock, written by the reader.
  std::atomic<hal::TimeNs> last_frame_ns_{0};
  std::atomic<std::uint64_t> depth_frames_{0};
  std::atomic<std::uint64_t> colour_frames_{0};
  std::atomic<std::uint32_t> errors_{0};
  std::atomic<std::int32_t> last_error_code_{0};
  // The loop's.
  hal::DeviceHealth health_;
  std::uint64_t pairs_ = 0;
  std::uint32_t sequence_ = 0;
};

}  // namespace socnav::drivers::xtion
