#include "socnav/firmware/cycle_decision.hpp"

namespace socnav::firmware {

void encode(ByteWriter& out, const CycleDecision& d) {
  out.u8(d.navigation_state);
  out.u8(d.action);
  out.u32(d.trials);
  out.u8(d.deadline_reached ? 1 : 0);
  out.u32(d.cut.trials);
  out.u32(d.cut.expansions);
  out.u8(d.motion_mode);
  out.u8(d.motion_allowed ? 1 : 0);
  out.u32(d.active_stops);
  out.u64(d.planner_random);
  out.u64(d.tracks);
}

CycleDecision decode_decision(ByteReader& in) {
  CycleDecision d;
  d.navigation_state = in.u8();
  d.action = in.u8();
  d.trials = in.u32();
  d.deadline_reached = in.u8() != 0;
  d.cut.trials = in.u32();
  d.cut.expansions = in.u32();
  d.motion_mode = in.u8();
  d.motion_allowed = in.u8() != 0;
  d.active_stops = in.u32();
  d.planner_random = in.u64();
  d.tracks = in.u64();
  return d;
}

hal::FixedString<160> describe_difference(const CycleDecision& recorded,
                                          const CycleDecision& replayed) {
  hal::FixedString<160> text;
  const auto differs = [&text](const char* field, std::uint64_t a, std::uint64_t b) {
    if (a == b || !text.empty()) return;
    text.format("%s: recorded %llu (0x%llx), replayed %llu (0x%llx)", field,
                static_cast<unsigned long long>(a), static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b), static_cast<unsigned long long>(b));
  };
  differs("navigation state", recorded.navigation_state, replayed.navigation_state);
  differs("action", recorded.action, replayed.action);
  differs("trials", recorded.trials, replayed.trials);
  differs("deadline reached", recorded.deadline_reached, replayed.deadline_reached);
  differs("search cut at trial", recorded.cut.trials, replayed.cut.trials);
  differs("search cut at expansion", recorded.cut.expansions, replayed.cut.expansions);
  differs("motion mode", recorded.motion_mode, replayed.motion_mode);
  differs("motion allowed", recorded.motion_allowed, replayed.motion_allowed);
  differs("supervisor stops", recorded.active_stops, replayed.active_stops);
  differs("planner random state", recorded.planner_random, replayed.planner_random);
  differs("tracks", recorded.tracks, replayed.tracks);
  return text;
}

std::uint64_t fnv1a(const void* bytes, std::size_t size, std::uint64_t hash) {
  const auto* p = static_cast<const std::uint8_t*>(bytes);
  for (std::size_t k = 0; k < size; ++k) {
    hash ^= p[k];
    hash *= 0x100000001b3ull;
  }
  return hash;
}

}  // namespace socnav::firmware
