#pragma once
// One run as the paper's Fig. 7 draws it: the social planner's local window (11 x 11 cells round
// the robot's cell) at the start of each planning step, in time order. Each panel shows the walls
// and the global path's cells, the robot and its heading, and each person by their true awareness
// (filled green: aware, red: not), ringed when the robot's G for them is +1. Under it is the
// action the planner took most often in that step, and how many of the step's cycles it was.
// The strip collects the panels as the run's trace goes by; it passes each cycle on to the next
// sink (the trace file, if any). It is written after the run.
#include <array>
#include <cstddef>
#include <cstdint>

#include "socnav/hal/result.hpp"
#include "socnav/hal/static_vector.hpp"
#include "socnav/sim/run_trace.hpp"
#include "socnav/sim/sim_session.hpp"

namespace socnav::firmware {

class TimeStrip final : public TraceSink {
 public:
  static constexpr std::size_t kMaxPanels = 30;
  static constexpr int kWindowHalf = 5;  // the social model's window: 11 cells a side
  static constexpr int kWindowSide = 2 * kWindowHalf + 1;

  // A new run of `session`: a panel every `step_s` from its start. Each cycle goes on to `next`.
  void begin(const SimSession& session, double step_s, TraceSink* next);
  void write(const TraceCycle& cycle) override;
  hal::Status write_svg(const char* path, const SimRunResult& result) const;

  std::size_t panels() const { return panels_.size(); }
  // Steps the run had beyond the strip's capacity (not drawn).
  std::uint32_t steps_left_out() const { return left_out_; }

 private:
  struct Panel {
    double t_s = 0.0;
    double robot_x_m = 0.0, robot_y_m = 0.0, robot_yaw_rad = 0.0;
    std::int32_t centre_i = 0, centre_j = 0;  // the robot's cell
    std::array<bool, kWindowSide * kWindowSide> blocked{};
    std::array<bool, kWindowSide * kWindowSide> on_path{};
    hal::StaticVector<TracePerson, hal::sim::Scenario::kMaxPeople> people;
    // Over the step, by action: idle first, then the social planner's.
    std::array<std::uint32_t, 1 + planner::kSocialActionCount> action_cycles{};
    std::uint32_t contacts = 0;  // begun in the step
  };
  void capture(const TraceCycle& cycle);

  const SimSession* session_ = nullptr;
  TraceSink* next_ = nullptr;
  double step_s_ = 1.0;
  double next_panel_s_ = 0.0;
  std::uint32_t left_out_ = 0;
  hal::StaticVector<Panel, kMaxPanels> panels_;
};

}  // namespace socnav::firmware
