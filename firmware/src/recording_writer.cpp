#include "socnav/firmware/recording_writer.hpp"

#include "socnav/firmware/firmware.hpp"

namespace socnav::firmware {

hal::Status RecordingWriter::start(const Firmware& firmware) {
  stop();
  const FlightRecorder& recorder = firmware.recorder();
  if (!recorder.enabled()) {
    return hal::Error::make(hal::ErrorCode::kUnavailable,
                            "the flight recorder is off (recorder.seconds: 0): nothing to write");
  }
  firmware_ = &firmware;
  description_ = encode_run_description(firmware);
  frames_capacity_ = recorder.ring_bytes();
  frames_ = std::make_unique<std::uint8_t[]>(frames_capacity_);
  stopping_ = false;
  busy_ = false;
  ready_ = false;
  thread_ = std::thread([this] { run(); });
  // Initialisation may wait: once the thread waits for work, only a write in progress (or its
  // last bookkeeping) can make a hand-over find the lock taken.
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return ready_; });
  return hal::Status::success();
}

bool RecordingWriter::submit(const char* path) {
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || busy_ || firmware_ == nullptr || stopping_) {
    ++refused_busy_;
    return false;
  }
  const FlightRecorder& recorder = firmware_->recorder();
  frames_bytes_ = recorder.copy_frames({frames_.get(), frames_capacity_});
  ring_ = ring_state(recorder);
  path_.assign(path);
  busy_ = true;
  wake_.notify_one();
  return true;
}

void RecordingWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  ready_ = true;
  idle_.notify_all();
  for (;;) {
    wake_.wait(lock, [this] { return busy_ || stopping_; });
    if (busy_) {
      lock.unlock();  // the loop leaves the buffer alone while busy_
      const hal::Status written =
          write_recording_file(path_.c_str(), ring_, description_, {frames_.get(), frames_bytes_});
      lock.lock();
      if (written) {
        ++written_;
      } else {
        ++failed_;
        last_error_.assign(written.error().message.view());
      }
      busy_ = false;
      idle_.notify_all();
      continue;
    }
    if (stopping_) return;
  }
}

void RecordingWriter::wait_idle() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return !busy_; });
}

void RecordingWriter::stop() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

std::uint64_t RecordingWriter::written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

std::uint64_t RecordingWriter::failed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failed_;
}

hal::FixedString<256> RecordingWriter::last_error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_error_;
}

}  // namespace socnav::firmware
