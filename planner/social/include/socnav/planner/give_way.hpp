#pragma once
// Stepping out of a walker's way. The paper's robot Waits for a person it does not know to have
// seen it, and a person who has seen it stops short (the model's premise). One who has not walks
// on, and a robot that stands in their line is walked into: in 100 runs of the paper scenario four
// of the five contacts were an unaware walker coming head-on down a corridor at a robot that
// waited there. People standing aside for someone who has not seen them do not stand in the
// line: they step off it. So when the base is to stand, or to go on as the plan says, and a
// walker not known to be aware would still come within the walker guard's clearance of it within
// its horizon (the guard's own settings: one notion of a walker's way),
// it steps, holonomic as the HSR's base is, at `speed_mps` along whichever of 16 headings keeps
// everyone farthest away, at most `max_step_m` (less where a wall leaves less), and only where the
// map leaves `wall_clearance_m` round the base's centre (checked in metres: a grid map's 0.75 m
// pixels and their inflation are too coarse to tell a base 0.2 m from a wall from one 0.5 m away).
// It turns no further: the control stage's protective field, laid along the step, guards what the
// map does not know.
#include <span>

#include "socnav/hal/hsr.hpp"
#include "socnav/planner/obstacle_map.hpp"
#include "socnav/planner/people_belief.hpp"
#include "socnav/planner/walker_guard.hpp"

namespace socnav::planner {

struct GiveWayConfig {
  bool enabled = true;
  double speed_mps = hal::hsr::kMaxSpeedMps;
  double max_step_m = 0.6;   // then it stands again, off the walker's line
  double min_gain_m = 0.05;  // what a step must win over the planned motion to be taken
  double wall_clearance_m = hal::hsr::kBaseRadiusM + 0.05;
};

struct GiveWayStep {
  bool taken = false;
  int heading = -1;                   // of the kGiveWayHeadings (taken only)
  double vx_mps = 0.0, vy_mps = 0.0;  // in the map's frame
  double planned_gap_m = 0.0;         // the least distance to anyone if the base did as planned
  double stepping_gap_m = 0.0;        // and stepping (taken only)
};

inline constexpr int kGiveWayHeadings = 16;

// The step for a base about to do `planned` (speed 0: stand) among `people`, on `map`; not taken
// when no unaware walker comes within the clearance, or no step gains on the plan.
// Who is a walker, how far ahead they are followed and how near is too near are `guard`'s.
// `under_way` is the heading of the step the base took last cycle (-1: none). A step under way
// goes on while it is no worse than the plan; only a new one must gain `min_gain_m`. Without
// that, a step the tracker's lagging velocity made look a few centimetres less good after a
// walker turned ended half-taken: the base stepped out of the line and drove back into it
// (paper run 20: give way, go, contact).
GiveWayStep plan_give_way(const BaseMotion& planned, std::span<const PersonReport> people,
                          const ObstacleMap& map, const WalkerGuardConfig& guard,
                          const GiveWayConfig& config, int under_way = -1);

}  // namespace socnav::planner
