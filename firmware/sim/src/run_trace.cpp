#include "socnav/sim/run_trace.hpp"

namespace socnav::firmware {

const char* to_string(TraceAction action) {
  switch (action) {
    case TraceAction::kIdle:
      return "idle";
    case TraceAction::kGo:
      return "go";
    case TraceAction::kWait:
      return "wait";
    case TraceAction::kAvoid:
      return "avoid";
    case TraceAction::kSlow:
      return "slow";
    case TraceAction::kSideLeft:
      return "side-left";
    case TraceAction::kSideRight:
      return "side-right";
    case TraceAction::kGiveWay:
      return "give-way";
  }
  return "?";
}

}  // namespace socnav::firmware
