#pragma once
// What the planning stages ask the control stage for. No request, no motion: until a planner
// stage writes one this cycle, control commands a stop.
#include <cstdint>

namespace socnav::firmware {

struct MotionRequest {
  float vx_mps = 0.0f;
  float vy_mps = 0.0f;
  float wz_radps = 0.0f;
  std::uint64_t cycle = 0;  // the cycle that wrote it; older requests are not used
  bool valid = false;
};

}  // namespace socnav::firmware
