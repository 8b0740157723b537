#include "socnav/drivers/xtion/xtion_camera.hpp"

#include <OpenNI.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "socnav/drivers/xtion/frame_copy.hpp"

namespace socnav::drivers::xtion {
namespace {

// The Xtion's fields of view, for a device that reports none (OpenNI2's Dummy device reports 0).
constexpr float kXtionHorizontalFovRad = 1.0122910f;  // 58 degrees
constexpr float kXtionVerticalFovRad = 0.7853982f;    // 45 degrees

// OpenNI2 is initialised once for all the cameras a process opens.
int g_openni_users = 0;

bool initialise_openni() {
  if (g_openni_users == 0 && openni::OpenNI::initialize() != openni::STATUS_OK) return false;
  ++g_openni_users;
  return true;
}

void release_openni() {
  if (g_openni_users > 0 && --g_openni_users == 0) openni::OpenNI::shutdown();
}

// Asks for `width` x `height` at `fps` in `format`, if the sensor lists such a mode.
void prefer_mode(openni::VideoStream& stream, openni::PixelFormat format) {
  const openni::SensorInfo& info = stream.getSensorInfo();
  const openni::Array<openni::VideoMode>& modes = info.getSupportedVideoModes();
  for (int i = 0; i < modes.getSize(); ++i) {
    const openni::VideoMode& m = modes[i];
    if (m.getResolutionX() == hal::RgbdFrame::kMaxWidthPx &&
        m.getResolutionY() == hal::RgbdFrame::kMaxHeightPx && m.getFps() == 30 &&
        m.getPixelFormat() == format) {
      (void)stream.setVideoMode(m);  // refused by some devices (the Dummy): keep theirs
      return;
    }
  }
}

}  // namespace

struct XtionCamera::Device {
  openni::Device device;
  openni::VideoStream depth;
  openni::VideoStream colour;
  openni::VideoFrameRef frame;
};

hal::Result<std::unique_ptr<XtionCamera>> XtionCamera::open(const XtionConfig& config,
                                                            const hal::Clock& clock) {
  if (!initialise_openni()) {
    return hal::Error::make(hal::ErrorCode::kUnavailable, "OpenNI2 would not start: %s",
                            openni::OpenNI::getExtendedError());
  }
  std::unique_ptr<XtionCamera> camera(new XtionCamera(clock));
  camera->config_ = config;
  camera->device_ = std::make_unique<Device>();
  Device& d = *camera->device_;
  const char* uri =
      config.uri != nullptr && config.uri[0] != '\0' ? config.uri : openni::ANY_DEVICE;
  if (d.device.open(uri) != openni::STATUS_OK) {
    camera->close();
    return hal::Error::make(hal::ErrorCode::kNotFound, "camera '%s' could not be opened: %s",
                            uri == openni::ANY_DEVICE ? "(the first device)" : uri,
                            openni::OpenNI::getExtendedError());
  }
  if (d.depth.create(d.device, openni::SENSOR_DEPTH) != openni::STATUS_OK ||
      d.colour.create(d.device, openni::SENSOR_COLOR) != openni::STATUS_OK) {
    camera->close();
    return hal::Error::make(hal::ErrorCode::kUnavailable,
                            "camera '%s' has no depth and colour streams: %s", uri,
                            openni::OpenNI::getExtendedError());
  }
  prefer_mode(d.depth, openni::PIXEL_FORMAT_DEPTH_1_MM);
  prefer_mode(d.colour, openni::PIXEL_FORMAT_RGB888);
  if (d.device.isImageRegistrationModeSupported(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR)) {
    camera->registered_ = d.device.setImageRegistrationMode(
                              openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR) == openni::STATUS_OK;
  }
  (void)d.device.setDepthColorSyncEnabled(true);  // a recording or the Dummy may refuse it
  if (d.depth.start() != openni::STATUS_OK || d.colour.start() != openni::STATUS_OK) {
    camera->close();
    return hal::Error::make(hal::ErrorCode::kUnavailable, "camera '%s' would not stream: %s", uri,
                            openni::OpenNI::getExtendedError());
  }
  const openni::VideoMode mode = d.colour.getVideoMode();
  const int w = mode.getResolutionX(), h = mode.getResolutionY();
  if (w <= 0 || h <= 0 || w > hal::RgbdFrame::kMaxWidthPx || h > hal::RgbdFrame::kMaxHeightPx) {
    camera->close();
    return hal::Error::make(
        hal::ErrorCode::kCapacity, "camera '%s' streams %dx%d: at most %ux%u fits the frame", uri,
        w, h, unsigned{hal::RgbdFrame::kMaxWidthPx}, unsigned{hal::RgbdFrame::kMaxHeightPx});
  }
  camera->width_ = static_cast<std::uint16_t>(w);
  camera->height_ = static_cast<std::uint16_t>(h);
  float hfov = d.colour.getHorizontalFieldOfView(), vfov = d.colour.getVerticalFieldOfView();
  if (!(hfov > 0.1f && hfov < 3.0f)) hfov = kXtionHorizontalFovRad;
  if (!(vfov > 0.1f && vfov < 3.0f)) vfov = kXtionVerticalFovRad;
  camera->intrinsics_ = {0.5f * static_cast<float>(w) / std::tan(0.5f * hfov),
                         0.5f * static_cast<float>(h) / std::tan(0.5f * vfov),
                         0.5f * static_cast<float>(w) - 0.5f,
                         0.5f * static_cast<float>(h) - 0.5f,
                         camera->width_,
                         camera->height_};
  camera->health_.state = hal::DeviceState::kOk;
  camera->last_frame_ns_ = clock.now_ns();
  XtionCamera* self = camera.get();
  camera->reader_ = std::thread([self] { self->read_device(); });
  return camera;
}

XtionCamera::XtionCamera(const hal::Clock& clock) : clock_(clock) {}

XtionCamera::~XtionCamera() {
  close();
}

void XtionCamera::close() {
  if (closed_) return;
  closed_ = true;
  stop_ = true;
  if (reader_.joinable()) reader_.join();
  if (device_) {
    Device& d = *device_;
    d.frame.release();
    d.depth.stop();
    d.colour.stop();
    // OpenNI2's Dummy device crashes when a stream is destroyed right after stop(); its worker
    // needs a moment. Only at shutdown, never in the cycle.
    const timespec pause{0, 150'000'000};
    nanosleep(&pause, nullptr);
    d.depth.destroy();
    d.colour.destroy();
    d.device.close();
    device_.reset();
  }
  release_openni();
  health_.state = hal::DeviceState::kNotStarted;
}

void XtionCamera::read_device() {
  Device& d = *device_;
  openni::VideoStream* streams[] = {&d.depth, &d.colour};
  while (!stop_) {
    int ready = -1;
    // Blocking here is the point of the thread: a tenth of a second at most, to see stop_.
    if (openni::OpenNI::waitForAnyStream(streams, 2, &ready, 100) != openni::STATUS_OK) continue;
    if (ready < 0 || ready > 1 || streams[ready]->readFrame(&d.frame) != openni::STATUS_OK) {
      ++errors_;
      continue;
    }
    take_frame(ready);
    publish_if_paired();
  }
}

void XtionCamera::take_frame(int stream) {
  const openni::VideoFrameRef& f = device_->frame;
  const hal::TimeNs now = clock_.now_ns();
  const openni::PixelFormat format = f.getVideoMode().getPixelFormat();
  FrameView view;
  view.width = f.getWidth();
  view.height = f.getHeight();
  view.stride_bytes = f.getStrideInBytes();
  view.layout = format == openni::PIXEL_FORMAT_DEPTH_1_MM     ? PixelLayout::kDepth1mm
                : format == openni::PIXEL_FORMAT_DEPTH_100_UM ? PixelLayout::kDepth100um
                : format == openni::PIXEL_FORMAT_RGB888       ? PixelLayout::kRgb888
                                                              : PixelLayout::kOther;
  view.data = f.getData();
  view.data_bytes = f.getDataSize() > 0 ? static_cast<std::size_t>(f.getDataSize()) : 0;
  const FrameCopy copied = stream == 0 ? copy_depth(view, width_, height_, depth_)
                                       : copy_colour(view, width_, height_, colour_);
  if (copied != FrameCopy::kCopied) {
    ++errors_;  // a frame of another size, format or layout: not ours to guess at
    last_error_code_ = static_cast<std::int32_t>(format);
    return;
  }
  if (stream == 0) {
    depth_stamp_ns_ = now;
    ++depth_frames_;
  } else {
    colour_stamp_ns_ = now;
    ++colour_frames_;
  }
  last_frame_ns_ = now;
}

void XtionCamera::publish_if_paired() {
  if (depth_stamp_ns_ <= published_ns_ || colour_stamp_ns_ <= published_ns_) return;
  published_ns_ = std::max(depth_stamp_ns_, colour_stamp_ns_);
  const std::size_t pixels = std::size_t{width_} * height_;
  Slot& slot = pairs_buffer_.back();
  std::copy_n(depth_.begin(), pixels, slot.depth.begin());
  std::copy_n(colour_.begin(), 3 * pixels, slot.rgb.begin());
  slot.stamp_ns = published_ns_;
  pairs_buffer_.publish();
}

hal::ReadResult XtionCamera::read_latest(hal::RgbdFrame& out) {
  if (closed_ || !device_) return hal::ReadResult::kUnavailable;
  const hal::TimeNs now = clock_.now_ns();
  const bool stalled = now - last_frame_ns_.load() > hal::ms_to_ns(config_.stall_timeout_ms);
  if (stalled && health_.state == hal::DeviceState::kOk) ++health_.error_count;
  health_.state = stalled ? hal::DeviceState::kStale : hal::DeviceState::kOk;
  health_.error_count = std::max(health_.error_count, errors_.load());
  health_.last_error_code = last_error_code_.load();
  if (stalled) return hal::ReadResult::kUnavailable;
  if (!pairs_buffer_.take()) return hal::ReadResult::kNoNewData;
  const Slot& slot = pairs_buffer_.front();
  const std::size_t pixels = std::size_t{width_} * height_;
  out.stamp_ns = slot.stamp_ns;
  out.sequence = ++sequence_;
  out.intrinsics = intrinsics_;
  std::copy_n(slot.depth.begin(), pixels, out.depth_mm.begin());
  std::copy_n(slot.rgb.begin(), 3 * pixels, out.rgb.begin());
  ++pairs_;
  return hal::ReadResult::kNew;
}

}  // namespace socnav::drivers::xtion
