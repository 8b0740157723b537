#pragma once
// What the social planner decides each cycle: the action, and what the search did.
#include <cstdint>

#include "socnav/planner/despot/search_cut.hpp"

namespace socnav::planner {

// kGiveWay is no choice of the model's: it replaces a Wait or a Go that would leave the base in an
// unaware walker's way (planner/give_way.hpp).
enum class SocialAction : std::uint8_t {
  kGo,
  kWait,
  kAvoid,
  kSlow,
  kSideLeft,
  kSideRight,
  kGiveWay
};
inline constexpr int kSocialActionCount = 7;
const char* to_string(SocialAction action);

struct SocialDecision {
  SocialAction action = SocialAction::kWait;
  std::uint32_t trials = 0;
  std::uint32_t people = 0;  // in the window, planned for
  bool deadline_reached = false;
  despot::SearchCut cut;  // where the deadline ended the search (for a replay)
  // What the search's tree took of its pools (their high-water marks are the soak's check).
  std::uint32_t tree_vnodes = 0, tree_qnodes = 0, tree_particles = 0;
  bool no_path = false;
  bool passage_go = false;         // the model's Wait made Go: the base stood in a passage
  bool walker_guard_held = false;  // the model's Go (or Slow, or a side-step) held: a walker's way
  // For the control stage (continuous variant): share of full speed, offset to the path's left.
  double speed_scale = 1.0;
  double lateral_offset_m = 0.0;
  // Give-way: the step's velocity, in the map's frame.
  double give_way_vx_mps = 0.0, give_way_vy_mps = 0.0;
};

}  // namespace socnav::planner
