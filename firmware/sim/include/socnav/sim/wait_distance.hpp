#pragma once
// The paper's proximity figure for one kind of person: the distance to the closest person while
// the robot waits, summed per cycle of waiting (a long wait weighs as much as it lasts).
#include <cstdint>
#include <limits>

namespace socnav::firmware {

struct WaitDistance {
  double sum_m = 0.0;
  std::uint64_t cycles = 0;

  void add(double distance_m) {
    sum_m += distance_m;
    ++cycles;
  }
  void add(const WaitDistance& other) {
    sum_m += other.sum_m;
    cycles += other.cycles;
  }
  // NaN (null in the JSON) when the robot never waited near such a person.
  double mean_m() const {
    return cycles > 0 ? sum_m / static_cast<double>(cycles)
                      : std::numeric_limits<double>::quiet_NaN();
  }
};

}  // namespace socnav::firmware
