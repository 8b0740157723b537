#include "socnav/planner/despot/laser_tag.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::planner::despot {
namespace {

constexpr int kBeamDx[LaserTag::kBeams] = {0, 0, 1, -1, 1, 1, -1, -1};  // N S E W NE SE SW NW
constexpr int kBeamDy[LaserTag::kBeams] = {1, -1, 0, 0, 1, -1, -1, 1};

double normal_cdf(double x, double sigma) {
  return 0.5 * std::erfc(-x / (sigma * std::sqrt(2.0)));
}

}  // namespace

LaserTag::LaserTag(std::uint64_t layout_seed) {
  StepRandom rng(layout_seed);
  std::array<char, kWidth * kHeight> rows{};
  // Obstacles in 8 distinct random cells; drawn again until every free cell reaches every other.
  for (bool connected = false; !connected;) {
    rows.fill('.');
    for (int placed = 0; placed < kObstacles;) {
      const std::uint32_t cell = rng.below(kWidth * kHeight);
      if (rows[cell] == '#') continue;
      rows[cell] = '#';
      ++placed;
    }
    floor_.build(kWidth, kHeight, std::string_view(rows.data(), rows.size()));
    connected = true;
    for (int c = 1; c < floor_.cell_count() && connected; ++c)
      connected = floor_.distance(0, c) != 0xFF;
  }
  for (int c = 0; c < floor_.cell_count(); ++c) {
    for (int beam = 0; beam < kBeams; ++beam) {
      int steps = 1;
      while (!blocked(floor_.x_of(c) + steps * kBeamDx[beam],
                      floor_.y_of(c) + steps * kBeamDy[beam])) {
        ++steps;
      }
      wall_steps_[c][beam] = static_cast<std::uint8_t>(steps);
    }
  }
  // A reading r of a beam whose true range is `range` is the half-normal noise's mass that lands
  // in [r, r + 1) below the range; the mass below zero reads 0.
  for (int diagonal = 0; diagonal < 2; ++diagonal) {
    for (int steps = 1; steps <= TagFloor::kMaxSide; ++steps) {
      const double range = steps * (diagonal ? std::sqrt(2.0) : 1.0);
      double cumulative = 0.0;
      for (int r = 0; r < kMaxReadings; ++r) {
        double p = 0.0;
        if (r < range) {
          const double high = normal_cdf(std::min(range, r + 1.0) - range, kNoiseSigma);
          const double low = r == 0 ? 0.0 : normal_cdf(r - range, kNoiseSigma);
          p = 2.0 * (high - low);
        }
        reading_pmf_[diagonal][steps][r] = p;
        cumulative += p;
        reading_cdf_[diagonal][steps][r] = cumulative;
      }
    }
  }
}

int LaserTag::range_steps(const State& s, int beam) const {
  const int wall = wall_steps_[s.robot][beam];
  const int dx = floor_.x_of(s.opponent) - floor_.x_of(s.robot);
  const int dy = floor_.y_of(s.opponent) - floor_.y_of(s.robot);
  // The opponent blocks the beam when it stands on the ray, nearer than the wall.
  const int k = kBeamDx[beam] != 0 ? dx * kBeamDx[beam] : dy * kBeamDy[beam];
  if (k >= 1 && k < wall && dx == k * kBeamDx[beam] && dy == k * kBeamDy[beam]) return k;
  return wall;
}

bool LaserTag::step(State& s, StepRandom& rng, int action, double& reward, Observation& obs) const {
  const bool tagged = floor_.play(s.robot, s.opponent, action, rng, reward);
  if (tagged || s.robot == s.opponent) {
    obs = kSameCell;
    return tagged;
  }
  obs = 0;
  for (int beam = 0; beam < kBeams; ++beam) {
    const auto& cdf = reading_cdf_[is_diagonal(beam)][range_steps(s, beam)];
    const double u = rng.uniform();
    int r = 0;
    while (r + 1 < kMaxReadings && cdf[r] <= u && cdf[r + 1] > cdf[r]) ++r;
    obs |= static_cast<Observation>(r) << (beam * kBitsPerReading);
  }
  return false;
}

double LaserTag::observation_probability(const State& s, int, Observation obs) const {
  if (s.robot == s.opponent) return obs == kSameCell ? 1.0 : 0.0;
  if (obs == kSameCell) return 0.0;
  double p = 1.0;
  for (int beam = 0; beam < kBeams && p > 0.0; ++beam) {
    p *= reading_probability(beam, range_steps(s, beam), reading(obs, beam));
  }
  return p;
}

LaserTag::State LaserTag::sample_initial(StepRandom& rng) const {
  const auto cells = static_cast<std::uint32_t>(floor_.cell_count());
  return State{static_cast<std::uint8_t>(rng.below(cells)),
               static_cast<std::uint8_t>(rng.below(cells))};
}

}  // namespace socnav::planner::despot
