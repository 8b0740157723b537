#pragma once
// Frames SCIP replies out of a byte stream that TCP may split anywhere: bytes are appended as they
// arrive, and each complete reply (up to its empty line) is handed out once. Fixed storage: a reply
// longer than the buffer is dropped, counted, and the framer resynchronises on the next empty line.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace socnav::drivers::hokuyo {

class ReplyFramer {
 public:
  // An ME reply of 1081 steps is about 6.7 kB; room for two and a partial third.
  static constexpr std::size_t kCapacity = 24 * 1024;

  // Space to receive into (may be empty when the buffer holds only complete replies not yet
  // taken); then commit(n) the bytes written there.
  std::span<char> receive_space();
  void commit(std::size_t n);
  // Appends bytes (for tests and emulators that do not read from a socket).
  void append(std::string_view bytes);

  // The next complete reply without its terminating "\n\n" (valid until the next call that
  // changes the framer), or false when none is complete yet.
  bool next(std::string_view& reply);

  void clear();
  std::uint64_t overflows() const { return overflows_; }
  std::size_t buffered() const { return end_ - begin_; }

 private:
  void compact();

  std::array<char, kCapacity> buffer_{};
  std::size_t begin_ = 0;    // start of the first reply not handed out
  std::size_t end_ = 0;      // end of the received bytes
  std::size_t scanned_ = 0;  // where the search for "\n\n" resumes
  bool discarding_ = false;  // dropping the rest of an over-long reply
  std::uint64_t overflows_ = 0;
};

}  // namespace socnav::drivers::hokuyo
