#pragma once
// Where a deadline ended a search, so that the search can be run again without the clock and stop
// at the same place: a flight recording's replay (firmware/replayer.hpp). A deadline ends a
// search at one of two points: before a trial (`trials` trials done) or at an expansion it
// refuses for want of time (`expansions` expansions done); the other field is then kNever.
#include <cstdint>
#include <limits>

namespace socnav::planner::despot {

struct SearchCut {
  static constexpr std::uint32_t kNever = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t trials = kNever;
  std::uint32_t expansions = kNever;
  bool operator==(const SearchCut&) const = default;
};

}  // namespace socnav::planner::despot
