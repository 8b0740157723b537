#pragma once
// What the social planner decides each cycle: the action, and what the search did.
#include <cstdint>

namespace socnav::planner {

enum class SocialAction : std::uint8_t { kGo, kWait, kAvoid, kSlow, kSideLeft, kSideRight };
inline constexpr int kSocialActionCount = 6;
const char* to_string(SocialAction action);

struct SocialDecision {
  SocialAction action = SocialAction::kWait;
  std::uint32_t trials = 0;
  std::uint32_t people = 0;  // in the window, planned for
  bool deadline_reached = false;
  bool no_path = false;
  bool walker_guard_held = false;  // the model's Go (or Slow, or a side-step) held: a walker's way
  // For the control stage (continuous variant): share of full speed, offset to the path's left.
  double speed_scale = 1.0;
  double lateral_offset_m = 0.0;
};

}  // namespace socnav::planner
