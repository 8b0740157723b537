#pragma once
// The social planner's line of the timing-budget report: what it decided, how many DESPOT trials
// each decision had (the anytime search's depth of thought within the cycle), how often the
// search was cut by the deadline, and the health of the belief, the walker guard and the
// protective field.
#include <cstdint>

namespace socnav::firmware {

struct PlannerReport {
  bool wired = false;
  std::uint64_t go = 0, wait = 0, avoid = 0;
  std::uint64_t slow = 0, side_step = 0;  // the continuous variant's
  std::uint64_t give_way = 0;             // steps off an unaware walker's way
  std::uint64_t trials_total = 0;
  std::uint32_t trials_max = 0;
  std::uint32_t trials_min = 0;
  std::uint64_t deadline_cut = 0;  // searches ended by the deadline
  std::uint32_t belief_particles = 0;
  std::uint64_t belief_redraws = 0;  // people no particle explained, drawn anew
  std::uint64_t walker_guard_holds =
      0;                           // the model's Go made Wait: a walker's way (in the wait count)
  std::uint64_t passage_goes = 0;  // the model's Wait made Go: the base stood in a passage
  std::uint64_t protective_stops = 0;  // cycles the protective field held a Go

  std::uint64_t decisions() const { return go + wait + avoid + slow + side_step + give_way; }
  // Adds another run's figures (a simulation's runs, summed).
  void add(const PlannerReport& o) {
    const bool had = decisions() > 0;
    wired = wired || o.wired;
    go += o.go;
    wait += o.wait;
    avoid += o.avoid;
    slow += o.slow;
    side_step += o.side_step;
    give_way += o.give_way;
    trials_total += o.trials_total;
    if (o.decisions() > 0)
      trials_min = had ? (o.trials_min < trials_min ? o.trials_min : trials_min) : o.trials_min;
    trials_max = o.trials_max > trials_max ? o.trials_max : trials_max;
    deadline_cut += o.deadline_cut;
    belief_particles = o.belief_particles;
    belief_redraws += o.belief_redraws;
    walker_guard_holds += o.walker_guard_holds;
    passage_goes += o.passage_goes;
    protective_stops += o.protective_stops;
  }
  double trials_mean() const {
    return decisions() == 0 ? 0.0
                            : static_cast<double>(trials_total) / static_cast<double>(decisions());
  }
};

}  // namespace socnav::firmware
