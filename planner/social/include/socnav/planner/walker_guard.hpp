#pragma once
// A check in metres under the social planner's choice. The grid model sees a walker's course in
// whole cells a step: one who comes down a corridor on a slant is, to it, a cell to the side all
// the way, and when every action is inside R_non_aware the search picks the one that is over
// soonest, which is driving at them. So before the base moves on, each walker the robot does not
// know to be aware (the aware ones stop short, as the model says) is followed at their tracked
// velocity for a few seconds against the base going on at its speed: if that brings the two
// nearer than `clearance_m`, and nearer than if the base stood, it stands.
#include <span>

#include "socnav/planner/people_belief.hpp"

namespace socnav::planner {

struct WalkerGuardConfig {
  bool enabled = true;
  double horizon_s = 3.0;     // looked ahead: a walker at 0.8 m/s and the base meet 3 m apart
  double clearance_m = 0.65;  // the base's radius, a person's half-width, and a margin
  double walking_mps = 0.3;   // slower is a person standing (a track's velocity noise)
};

struct BaseMotion {
  double x_m = 0.0, y_m = 0.0;
  double heading_rad = 0.0;
  double speed_mps = 0.0;
};

// Whether driving on as `base` says would bring it within the clearance of a walker of `people`
// who is not known to be aware, and nearer than standing still would.
bool walker_guard_holds(const BaseMotion& base, std::span<const PersonReport> people,
                        const WalkerGuardConfig& config);

}  // namespace socnav::planner
