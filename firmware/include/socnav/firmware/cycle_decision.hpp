#pragma once
// What one cycle decided, as the flight recorder keeps it and a replay checks it: the navigation
// state, the planner's action and search, the motion the plan stage asked for, the supervisor's
// verdict, and digests of the planner's random state and of the tracked people. Two runs of the
// same code on the same inputs give equal decisions, bit for bit.
#include <cstdint>

#include "socnav/firmware/byte_codec.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/planner/despot/search_cut.hpp"

namespace socnav::firmware {

struct CycleDecision {
  static constexpr std::uint8_t kNoAction = 0xFF;

  std::uint8_t navigation_state = 0;  // planner::NavigationState
  std::uint8_t action = kNoAction;    // planner::SocialAction of the plan stage's last search
  std::uint32_t trials = 0;
  bool deadline_reached = false;
  planner::despot::SearchCut cut;  // where the deadline ended it: a replay stops it there
  std::uint8_t motion_mode = 0;    // MotionMode
  bool motion_allowed = false;
  std::uint32_t active_stops = 0;    // the supervisor's StopReason bits
  std::uint64_t planner_random = 0;  // FNV-1a of the social planner's generator state
  std::uint64_t tracks = 0;          // FNV-1a of the confirmed tracks (id, x, y) and their G

  bool operator==(const CycleDecision&) const = default;
};

void encode(ByteWriter& out, const CycleDecision& d);
CycleDecision decode_decision(ByteReader& in);

// The first field that differs, with both values ("action: recorded 0, replayed 1").
hal::FixedString<160> describe_difference(const CycleDecision& recorded,
                                          const CycleDecision& replayed);

// FNV-1a, 64 bits, over `bytes` continuing from `hash`: the recording's digests.
inline constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;
std::uint64_t fnv1a(const void* bytes, std::size_t size, std::uint64_t hash = kFnvOffset);

}  // namespace socnav::firmware
