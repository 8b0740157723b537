#include "socnav/planner/people_belief.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "socnav/planner/systematic_resampling.hpp"

namespace socnav::planner {
namespace {

// (a b; b c) + floor^2 I, inverted, applied to (dx, dy): the squared Mahalanobis distance.
double mahalanobis_sq(double dx, double dy, double a, double b, double c, double floor) {
  a += floor * floor;
  c += floor * floor;
  const double det = a * c - b * b;
  if (!(det > 0.0)) return std::numeric_limits<double>::infinity();
  return (c * dx * dx - 2.0 * b * dx * dy + a * dy * dy) / det;
}

// A draw from N(mean, (a b; b c) + floor^2 I) by its Cholesky factor.
void draw_gaussian(double mx, double my, double a, double b, double c, double floor,
                   hal::Random& rng, float& x, float& y) {
  a += floor * floor;
  c += floor * floor;
  const double l11 = std::sqrt(std::max(a, 0.0));
  const double l21 = l11 > 0.0 ? b / l11 : 0.0;
  const double l22 = std::sqrt(std::max(c - l21 * l21, 0.0));
  const double n1 = rng.normal(), n2 = rng.normal();
  x = static_cast<float>(mx + l11 * n1);
  y = static_cast<float>(my + l21 * n1 + l22 * n2);
}

}  // namespace

hal::Status PeopleBelief::init(const PeopleBeliefConfig& config) {
  if (config.particles == 0)
    return hal::Error::make(hal::ErrorCode::kInvalidArgument, "people belief: no particles");
  if (!(config.awareness_error > 0.0 && config.awareness_error < 0.5) ||
      !(config.evidence_time_s > 0.0)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "people belief: the awareness error must lie in (0, 0.5) and the "
                            "evidence time be positive");
  }
  config_ = config;
  particles_ = std::make_unique<Hypothesis[]>(config.particles);
  resampled_ = std::make_unique<Hypothesis[]>(config.particles);
  weights_ = std::make_unique<double[]>(config.particles);
  reset();
  return hal::Status::success();
}

void PeopleBelief::reset() {
  slot_ids_.fill(kFree);
  depletions_ = 0;
  for (std::uint32_t n = 0; n < config_.particles; ++n) {
    particles_[n] = Hypothesis{};
    weights_[n] = 1.0 / config_.particles;
  }
}

std::size_t PeopleBelief::pool_bytes() const {
  return config_.particles * (2 * sizeof(Hypothesis) + sizeof(double));
}

double PeopleBelief::distance_sq(const PersonHypothesis& h, const PersonReport& r) const {
  return mahalanobis_sq(h.x_m - r.x_m, h.y_m - r.y_m, r.pos_xx, r.pos_xy, r.pos_yy,
                        config_.min_sigma_m) +
         mahalanobis_sq(h.vx_mps - r.vx_mps, h.vy_mps - r.vy_mps, r.vel_xx, r.vel_xy, r.vel_yy,
                        config_.min_speed_sigma_mps);
}

void PeopleBelief::draw_slot(int slot, const PersonReport& r, hal::Random& rng) {
  const double reliable = 1.0 - config_.awareness_error;
  for (std::uint32_t n = 0; n < config_.particles; ++n) {
    PersonHypothesis& h = particles_[n][static_cast<std::size_t>(slot)];
    draw_gaussian(r.x_m, r.y_m, r.pos_xx, r.pos_xy, r.pos_yy, config_.min_sigma_m, rng, h.x_m,
                  h.y_m);
    draw_gaussian(r.vx_mps, r.vy_mps, r.vel_xx, r.vel_xy, r.vel_yy, config_.min_speed_sigma_mps,
                  rng, h.vx_mps, h.vy_mps);
    h.aware = static_cast<std::uint8_t>((rng.uniform() < reliable) == r.aware);
    h.present = 1;
  }
}

PeopleBelief::UpdateStats PeopleBelief::update(std::span<const PersonReport> reports, double dt_s,
                                               hal::Random& rng) {
  UpdateStats stats;
  const std::uint32_t K = config_.particles;
  if (reports.size() > kMaxPeople) reports = reports.first(kMaxPeople);
  const auto report_of = [&](std::uint32_t id) -> const PersonReport* {
    for (const PersonReport& r : reports) {
      if (r.id == id) return &r;
    }
    return nullptr;
  };

  // Lost tracks free their slots; the other people's hypotheses stay as they are.
  for (int s = 0; s < kMaxPeople; ++s) {
    if (slot_ids_[static_cast<std::size_t>(s)] == kFree ||
        report_of(slot_ids_[static_cast<std::size_t>(s)]) != nullptr) {
      continue;
    }
    slot_ids_[static_cast<std::size_t>(s)] = kFree;
    for (std::uint32_t n = 0; n < K; ++n) particles_[n][static_cast<std::size_t>(s)].present = 0;
    ++stats.losses;
  }

  // Prediction over the cycle: constant velocity with random acceleration; awareness may change.
  const double dt = std::max(0.0, dt_s);
  const double accel = config_.accel_sigma_mps2;
  const double change = std::clamp(config_.awareness_change_per_s * dt, 0.0, 1.0);
  for (std::uint32_t n = 0; n < K; ++n) {
    for (PersonHypothesis& h : particles_[n]) {
      if (!h.present) continue;
      const double ax = accel * rng.normal(), ay = accel * rng.normal();
      h.x_m = static_cast<float>(h.x_m + h.vx_mps * dt + 0.5 * ax * dt * dt);
      h.y_m = static_cast<float>(h.y_m + h.vy_mps * dt + 0.5 * ay * dt * dt);
      h.vx_mps = static_cast<float>(h.vx_mps + ax * dt);
      h.vy_mps = static_cast<float>(h.vy_mps + ay * dt);
      if (change > 0.0 && rng.uniform() < change) h.aware ^= 1;
    }
  }

  // New tracks take free slots, drawn from the report; a slot no particle explains is drawn anew.
  std::array<const PersonReport*, kMaxPeople>
      weigh{};  // the reports that weigh this cycle, by slot
  for (const PersonReport& r : reports) {
    int slot = -1;
    for (int s = 0; s < kMaxPeople; ++s) {
      if (slot_ids_[static_cast<std::size_t>(s)] == r.id) slot = s;
    }
    if (slot < 0) {
      for (int s = 0; s < kMaxPeople && slot < 0; ++s) {
        if (slot_ids_[static_cast<std::size_t>(s)] == kFree) slot = s;
      }
      if (slot < 0) continue;  // cannot happen: at most kMaxPeople reports
      slot_ids_[static_cast<std::size_t>(slot)] = r.id;
      draw_slot(slot, r, rng);
      ++stats.births;
      continue;
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (std::uint32_t n = 0; n < K; ++n) {
      nearest = std::min(nearest, distance_sq(particles_[n][static_cast<std::size_t>(slot)], r));
    }
    if (!(nearest <= config_.gate_sq)) {
      draw_slot(slot, r, rng);
      ++stats.reinvigorated;
      ++depletions_;
      continue;
    }
    weigh[static_cast<std::size_t>(slot)] = &r;
  }

  // Importance weights, in logs so that eight people's likelihoods do not underflow.
  const double tempering = std::min(1.0, dt / config_.evidence_time_s);
  const double log_right = tempering * std::log(1.0 - config_.awareness_error);
  const double log_wrong = tempering * std::log(config_.awareness_error);
  double best = -std::numeric_limits<double>::infinity();
  for (std::uint32_t n = 0; n < K; ++n) {
    double log_w = std::log(std::max(weights_[n], 1e-300));
    for (int s = 0; s < kMaxPeople; ++s) {
      const PersonReport* r = weigh[static_cast<std::size_t>(s)];
      if (r == nullptr) continue;
      const PersonHypothesis& h = particles_[n][static_cast<std::size_t>(s)];
      log_w += -0.5 * distance_sq(h, *r) + ((h.aware != 0) == r->aware ? log_right : log_wrong);
    }
    weights_[n] = log_w;
    best = std::max(best, log_w);
  }
  double total = 0.0;
  for (std::uint32_t n = 0; n < K; ++n) {
    weights_[n] = std::exp(weights_[n] - best);
    total += weights_[n];
  }
  double sum_sq = 0.0;
  for (std::uint32_t n = 0; n < K; ++n) {
    weights_[n] /= total;
    sum_sq += weights_[n] * weights_[n];
  }
  stats.effective_size = 1.0 / sum_sq;
  if (stats.effective_size < 0.5 * K) {
    systematic_resample(
        K, K, rng, [&](std::size_t i) { return weights_[i]; },
        [&](std::size_t n, std::size_t i) { resampled_[n] = particles_[i]; });
    std::swap(particles_, resampled_);
    for (std::uint32_t n = 0; n < K; ++n) weights_[n] = 1.0 / K;
    stats.resampled = true;
  }
  return stats;
}

void PeopleBelief::sample(std::span<Hypothesis> out, hal::Random& rng) const {
  systematic_resample(
      config_.particles, out.size(), rng, [&](std::size_t i) { return weights_[i]; },
      [&](std::size_t n, std::size_t i) { out[n] = particles_[i]; });
}

double PeopleBelief::aware_probability(int slot) const {
  double p = 0.0;
  for (std::uint32_t n = 0; n < config_.particles; ++n) {
    if (particles_[n][static_cast<std::size_t>(slot)].aware) p += weights_[n];
  }
  return p;
}

void PeopleBelief::mean_position(int slot, double& x_m, double& y_m) const {
  x_m = y_m = 0.0;
  for (std::uint32_t n = 0; n < config_.particles; ++n) {
    x_m += weights_[n] * particles_[n][static_cast<std::size_t>(slot)].x_m;
    y_m += weights_[n] * particles_[n][static_cast<std::size_t>(slot)].y_m;
  }
}

}  // namespace socnav::planner
