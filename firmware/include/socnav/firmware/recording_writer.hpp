#pragma once
// Writes the flight recording to disk on a thread of its own, so that the loop never waits for a
// disk. Between two cycles the loop hands over a copy of the recorder's ring (a memcpy into a
// buffer allocated at start-up, under a lock the writer never holds while it writes); the writer
// thread then writes the file. A hand-over while the last file is still being written is refused
// and counted, not queued.
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "socnav/firmware/recording_file.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/result.hpp"

namespace socnav::firmware {

class Firmware;

class RecordingWriter {
 public:
  RecordingWriter() = default;
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;
  ~RecordingWriter() { stop(); }

  // Initialisation, once the firmware has its configuration and map: the run's description is
  // encoded, the copy's buffer sized to the ring, and the thread started.
  hal::Status start(const Firmware& firmware);
  // Between cycles: copies the ring and has it written to `path`. False (and nothing copied) when
  // the last file is still being written, or the writer is not started. No heap.
  bool submit(const char* path);
  // Waits until the file handed over last is written.
  void wait_idle();
  // Waits for the last file, then ends the thread.
  void stop();

  std::uint64_t written() const;
  std::uint64_t failed() const;
  std::uint64_t refused_busy() const { return refused_busy_; }
  // The last failure's message (empty when none).
  hal::FixedString<256> last_error() const;

 private:
  void run();

  const Firmware* firmware_ = nullptr;
  std::vector<std::uint8_t> description_;
  std::unique_ptr<std::uint8_t[]> frames_;
  std::size_t frames_capacity_ = 0;
  std::size_t frames_bytes_ = 0;
  RingState ring_;
  hal::FixedString<1024> path_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  bool busy_ = false;  // a copy is waiting or being written: the loop leaves the buffer alone
  bool stopping_ = false;
  bool ready_ = false;  // the thread has started and waits for work
  std::uint64_t written_ = 0;
  std::uint64_t failed_ = 0;
  std::uint64_t refused_busy_ = 0;  // the loop's thread only
  hal::FixedString<256> last_error_;
  std::thread thread_;
};

}  // namespace socnav::firmware
