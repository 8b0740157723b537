#pragma once
// A binary min-heap over ids 0..Capacity-1 with decrease-key, in fixed storage: the priority
// queue of the Dijkstra-ordered Bellman backups.
#include <array>
#include <cstdint>
#include <limits>

namespace socnav::planner {

template <std::uint32_t Capacity>
class IndexedHeap {
 public:
  static constexpr std::uint32_t kAbsent = std::numeric_limits<std::uint32_t>::max();

  IndexedHeap() { position_.fill(kAbsent); }

  // Empties the heap in O(size): every id not in the heap is already marked absent, so a search
  // that ran to the end leaves nothing to clean and one that stopped early cleans only its rest.
  void clear() {
    for (std::uint32_t at = 0; at < size_; ++at) position_[ids_[at]] = kAbsent;
    size_ = 0;
  }
  bool empty() const { return size_ == 0; }
  std::uint32_t size() const { return size_; }
  bool contains(std::uint32_t id) const { return position_[id] != kAbsent; }

  // Inserts `id` or lowers its key; a higher key leaves it unchanged.
  void push_or_decrease(std::uint32_t id, double key) {
    std::uint32_t at = position_[id];
    if (at == kAbsent) {
      at = size_++;
      ids_[at] = id;
      keys_[at] = key;
      position_[id] = at;
    } else if (key < keys_[at]) {
      keys_[at] = key;
    } else {
      return;
    }
    sift_up(at);
  }

  // Removes the id with the smallest key.
  std::uint32_t pop(double& key) {
    const std::uint32_t top = ids_[0];
    key = keys_[0];
    position_[top] = kAbsent;
    --size_;
    if (size_ > 0) {
      move(size_, 0);
      sift_down(0);
    }
    return top;
  }

 private:
  void move(std::uint32_t from, std::uint32_t to) {
    ids_[to] = ids_[from];
    keys_[to] = keys_[from];
    position_[ids_[to]] = to;
  }
  void sift_up(std::uint32_t at) {
    const std::uint32_t id = ids_[at];
    const double key = keys_[at];
    while (at > 0) {
      const std::uint32_t parent = (at - 1) / 2;
      if (keys_[parent] <= key) break;
      move(parent, at);
      at = parent;
    }
    ids_[at] = id;
    keys_[at] = key;
    position_[id] = at;
  }
  void sift_down(std::uint32_t at) {
    const std::uint32_t id = ids_[at];
    const double key = keys_[at];
    for (;;) {
      std::uint32_t child = 2 * at + 1;
      if (child >= size_) break;
      if (child + 1 < size_ && keys_[child + 1] < keys_[child]) ++child;
      if (keys_[child] >= key) break;
      move(child, at);
      at = child;
    }
    ids_[at] = id;
    keys_[at] = key;
    position_[id] = at;
  }

  std::array<std::uint32_t, Capacity> ids_{};
  std::array<double, Capacity> keys_{};
  std::array<std::uint32_t, Capacity> position_{};
  std::uint32_t size_ = 0;
};

}  // namespace socnav::planner
