#pragma once
// The CLEAR MOT figures of multi-object tracking (Bernardin & Stiefelhagen, EURASIP JIVP 2008),
// frame by frame: a correspondence kept from the last frame stays while it is within the match
// threshold; the rest are paired by the Hungarian method on distance; a ground-truth object
// paired with a different hypothesis than before is an id switch. MOTA = 1 - (misses + false
// positives + switches) / ground-truth objects; MOTP = mean distance of the matches.
#include <array>
#include <cstdint>
#include <span>

#include "socnav/perception/hungarian.hpp"

namespace socnav::perception {

struct MotCounts {
  std::uint64_t frames = 0;
  std::uint64_t ground_truth = 0;
  std::uint64_t matches = 0;
  std::uint64_t misses = 0;
  std::uint64_t false_positives = 0;
  std::uint64_t id_switches = 0;
  double distance_sum_m = 0.0;

  double mota() const {
    return ground_truth == 0 ? 0.0
                             : 1.0 - static_cast<double>(misses + false_positives + id_switches) /
                                         static_cast<double>(ground_truth);
  }
  double motp_m() const {
    return matches == 0 ? 0.0 : distance_sum_m / static_cast<double>(matches);
  }
  double recall() const {
    return ground_truth == 0 ? 0.0
                             : static_cast<double>(matches) / static_cast<double>(ground_truth);
  }
};

struct MotObject {
  std::uint32_t id = 0;
  double x_m = 0.0;
  double y_m = 0.0;
};

class ClearMot {
 public:
  static constexpr std::size_t kMaxObjects = 64;  // per frame, each side
  static constexpr std::size_t kMaxIdentities = 1024;

  explicit ClearMot(double threshold_m = 0.75) : threshold_m_(threshold_m) {}
  void frame(std::span<const MotObject> truth, std::span<const MotObject> hypotheses);
  const MotCounts& counts() const { return counts_; }

 private:
  struct Correspondence {
    std::uint32_t truth = 0;
    std::uint32_t hypothesis = 0;
  };
  int previous_of(std::uint32_t truth_id) const;

  double threshold_m_;
  MotCounts counts_;
  std::array<Correspondence, kMaxIdentities> last_{};
  std::size_t last_count_ = 0;
  Assignment<kMaxObjects> assignment_;
};

}  // namespace socnav::perception
