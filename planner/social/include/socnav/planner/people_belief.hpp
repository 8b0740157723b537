#pragma once
// The social planner's belief over the people near the robot: K_b joint particles (the authors'
// prototype: 5000) in fixed storage, corrected every cycle by sequential importance resampling
// from what the tracker reports.
//
// A particle holds, per person slot, a position and velocity in metres and an awareness bit.
// Each cycle it is predicted over the cycle's time with the tracker's own motion model (constant
// velocity, white random acceleration) and an awareness that may change at a small rate, weighted
// by the report's likelihood (the track's mean against the particle, under the track's
// covariance; G against the awareness bit, right with 1 - error), and resampled (systematic)
// when its effective size falls below half. The POMDP's own step lasts one cell at the robot's
// speed (3.4 s on the paper's grid), some 34 loop cycles: the belief moves at the loop's rate
// instead, and the G evidence is tempered to one full observation per planning step, since G is
// an integrator's output, not a fresh draw each cycle.
//
// Slots are bound to track ids: a new track takes a free slot and only that slot is drawn anew
// in every particle (from the track); a lost one frees its slot; the rest of the belief stays.
// When no particle explains a person any more (the report is beyond the gate from all of them:
// particle depletion) that slot alone is drawn anew from the report, and the event is counted
// for the health report.
#include <array>
#include <cstdint>
#include <memory>
#include <span>

#include "socnav/hal/random.hpp"
#include "socnav/hal/result.hpp"

namespace socnav::planner {

// What the tracker reports of one person this cycle, in the tracking frame.
struct PersonReport {
  std::uint32_t id = 0;
  double x_m = 0.0, y_m = 0.0;
  double vx_mps = 0.0, vy_mps = 0.0;
  double pos_xx = 0.0, pos_xy = 0.0, pos_yy = 0.0;  // position covariance, m^2
  double vel_xx = 0.0, vel_xy = 0.0, vel_yy = 0.0;  // velocity covariance, (m/s)^2
  bool aware = false;                               // G = +1
};

struct PeopleBeliefConfig {
  std::uint32_t particles = 5000;        // K_b, the authors' prototype
  double accel_sigma_mps2 = 0.5;         // random acceleration of a walker (the tracker's model)
  double awareness_error = 0.1;          // G's false-positive and false-negative rate
  double awareness_change_per_s = 0.02;  // how often a person's awareness may change
  double evidence_time_s = 3.4;          // G counts as one observation per this much time
  double min_sigma_m = 0.05;             // floor of the report's position spread
  double min_speed_sigma_mps = 0.05;     // and of its velocity spread
  double gate_sq = 18.4;  // chi-square, 4 dof, 0.1 %: beyond it a report is unexplained
};

struct PersonHypothesis {
  float x_m = 0.0f, y_m = 0.0f;
  float vx_mps = 0.0f, vy_mps = 0.0f;
  std::uint8_t aware = 0;
  std::uint8_t present = 0;
};

class PeopleBelief {
 public:
  static constexpr int kMaxPeople = 8;  // the social model's people
  using Hypothesis = std::array<PersonHypothesis, kMaxPeople>;

  struct UpdateStats {
    std::uint32_t births = 0;         // slots drawn for new tracks
    std::uint32_t losses = 0;         // slots freed
    std::uint32_t reinvigorated = 0;  // slots drawn anew because no particle explained them
    bool resampled = false;
    double effective_size = 0.0;
  };

  hal::Status init(const PeopleBeliefConfig& config);
  void reset();  // no one (and no depletions counted)

  // One cycle: `reports` (at most kMaxPeople, any order) after `dt_s` since the last update.
  UpdateStats update(std::span<const PersonReport> reports, double dt_s, hal::Random& rng);
  // `out.size()` joint hypotheses drawn by weight (systematic), for the planner's scenarios.
  void sample(std::span<Hypothesis> out, hal::Random& rng) const;

  // The track id bound to `slot`, or kFree.
  static constexpr std::uint32_t kFree = 0xFFFFFFFF;
  std::uint32_t slot_id(int slot) const { return slot_ids_[static_cast<std::size_t>(slot)]; }
  // The weighted share of particles in which the person of `slot` is aware.
  double aware_probability(int slot) const;
  // The weighted mean position of the person of `slot`.
  void mean_position(int slot, double& x_m, double& y_m) const;
  std::uint32_t size() const { return config_.particles; }
  std::uint64_t depletions() const { return depletions_; }
  std::size_t pool_bytes() const;

 private:
  void draw_slot(int slot, const PersonReport& report, hal::Random& rng);
  double distance_sq(const PersonHypothesis& h, const PersonReport& r) const;

  PeopleBeliefConfig config_;
  std::unique_ptr<Hypothesis[]> particles_;
  std::unique_ptr<Hypothesis[]> resampled_;
  std::unique_ptr<double[]> weights_;
  std::array<std::uint32_t, kMaxPeople> slot_ids_{};
  std::uint64_t depletions_ = 0;
};

}  // namespace socnav::planner
