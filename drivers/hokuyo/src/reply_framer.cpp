#include "socnav/drivers/hokuyo/reply_framer.hpp"

#include <algorithm>
#include <cstring>

namespace socnav::drivers::hokuyo {

std::span<char> ReplyFramer::receive_space() {
  if (end_ == buffer_.size()) compact();
  if (end_ == buffer_.size()) {
    // One reply fills the whole buffer and is still not complete: drop it and skip to the next
    // empty line.
    ++overflows_;
    discarding_ = true;
    const bool ends_in_lf = buffer_[end_ - 1] == '\n';
    begin_ = end_ = scanned_ = 0;
    if (ends_in_lf) buffer_[end_++] = '\n';  // keep the LF: it may pair with the next one
  }
  return {buffer_.data() + end_, buffer_.size() - end_};
}

void ReplyFramer::commit(std::size_t n) {
  end_ = std::min(buffer_.size(), end_ + n);
}

void ReplyFramer::append(std::string_view bytes) {
  while (!bytes.empty()) {
    const std::span<char> space = receive_space();
    const std::size_t n = std::min(space.size(), bytes.size());
    std::memcpy(space.data(), bytes.data(), n);
    commit(n);
    bytes.remove_prefix(n);
  }
}

bool ReplyFramer::next(std::string_view& reply) {
  for (;;) {
    // Stray empty lines between replies carry nothing. While discarding, an LF at the start may
    // close the dropped reply, so it stays.
    if (!discarding_) {
      while (begin_ < end_ && buffer_[begin_] == '\n') ++begin_;
    }
    std::size_t i = std::max(scanned_, begin_ + 1);
    while (i < end_ && !(buffer_[i] == '\n' && buffer_[i - 1] == '\n')) ++i;
    if (i >= end_) {
      scanned_ = std::max(end_, begin_);
      return false;
    }
    const std::size_t start = begin_;
    begin_ = scanned_ = i + 1;
    if (discarding_) {  // the tail of an over-long reply
      discarding_ = false;
      continue;
    }
    reply = std::string_view(buffer_.data() + start, i - 1 - start);
    return true;
  }
}

void ReplyFramer::clear() {
  begin_ = end_ = scanned_ = 0;
  discarding_ = false;
}

void ReplyFramer::compact() {
  if (begin_ == 0) return;
  std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
  end_ -= begin_;
  scanned_ -= std::min(scanned_, begin_);
  begin_ = 0;
}

}  // namespace socnav::drivers::hokuyo
