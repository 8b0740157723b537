#pragma once
// The people part of both social models' observations: eight bytes, one a person. 127 is "not
// reported"; otherwise the low seven bits are a cell of the 11 x 11 window round the robot and
// the high bit is the awareness estimate G.
#include <cstdint>

#include "socnav/planner/despot/despot_model.hpp"
#include "socnav/planner/social_model.hpp"

namespace socnav::planner {

inline constexpr std::uint8_t kNotReported = 127;
// A floor for reports a model calls impossible (a jump, a person the state does not have): the
// tracker is not the model, and one odd report must not empty the belief.
inline constexpr double kReportFloor = 1e-4;

inline std::uint8_t person_code(despot::Observation obs, int k) {
  return static_cast<std::uint8_t>((obs >> (8 * k)) & 0xFF);
}

// The probability of one person's report `code`: someone not there is not reported; someone there
// is missed at the miss rate, else reported in window cell c with `cell_probability(c)` and with
// G right with 1 - error.
template <typename CellProbability>
double person_report_probability(std::uint8_t code, bool present, bool aware,
                                 const SocialModelConfig& w, CellProbability&& cell_probability) {
  if (!present) return code == kNotReported ? 1.0 : kReportFloor;
  if (code == kNotReported) return w.observe_miss;
  const double cell = cell_probability(code & 0x7F);
  const bool aware_seen = (code & 0x80) != 0;
  return (1.0 - w.observe_miss) * (cell > kReportFloor ? cell : kReportFloor) *
         (aware_seen == aware ? 1.0 - w.awareness_error : w.awareness_error);
}

}  // namespace socnav::planner
