#include "socnav/planner/monte_carlo_localiser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace socnav::planner {

const char* to_string(LocaliserHealth health) {
  switch (health) {
    case LocaliserHealth::kNone:
      return "none";
    case LocaliserHealth::kLocalised:
      return "localised";
    case LocaliserHealth::kUncertain:
      return "uncertain";
    case LocaliserHealth::kLost:
      return "lost";
  }
  return "?";
}

const char* to_string(GlobalSearch search) {
  switch (search) {
    case GlobalSearch::kNone:
      return "none";
    case GlobalSearch::kSearching:
      return "searching";
    case GlobalSearch::kConfirming:
      return "confirming";
    case GlobalSearch::kFailed:
      return "failed";
  }
  return "?";
}

double PoseCovariance::position_std_m() const {
  // The larger eigenvalue of [[xx, xy], [xy, yy]].
  const double mean = 0.5 * (xx + yy), half_gap = std::hypot(0.5 * (xx - yy), xy);
  return std::sqrt(std::max(0.0, mean + half_gap));
}

hal::Status MonteCarloLocaliser::configure(const LocaliserConfig& c) {
  if (c.min_particles < 1 || c.min_particles > c.max_particles || c.max_particles > kMaxParticles ||
      c.search_max_particles < c.min_particles || c.search_max_particles > kMaxParticles) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "localisation: need 1 <= min_particles (%u) <= max_particles (%u) <= "
                            "%u, and search_max_particles (%u) between min_particles and %u",
                            c.min_particles, c.max_particles, kMaxParticles, c.search_max_particles,
                            kMaxParticles);
  }
  const bool positive =
      c.kld_epsilon > 0.0 && c.kld_z > 0.0 && c.bin_xy_m > 0.0 && c.bin_yaw_rad > 0.0 &&
      c.beams > 0 && c.update_distance_m >= 0.0 && c.update_angle_rad >= 0.0 &&
      c.stationary_update_s > 0.0 && c.stationary_jitter_m >= 0.0 &&
      c.stationary_jitter_rad >= 0.0 && c.alpha_slow > 0.0 && c.alpha_fast > c.alpha_slow &&
      c.alpha_fast <= 1.0 && c.uncertain_std_m > 0.0 && c.lost_std_m > c.uncertain_std_m &&
      c.uncertain_std_rad > 0.0 && c.lost_fit_ratio >= 0.0 && c.lost_fit_ratio < 1.0 &&
      c.match_distance_m > 0.0 && c.lost_match >= 0.0 && c.lost_match <= c.localised_match &&
      c.localised_match <= 1.0 && c.unmatched_random_share >= 0.0 &&
      c.unmatched_random_share <= 1.0 && c.motion.alpha1 >= 0.0 && c.motion.alpha2 >= 0.0 &&
      c.motion.alpha3 >= 0.0 && c.motion.alpha4 >= 0.0 && c.motion.alpha5 >= 0.0 &&
      c.confirm_turn_rad >= 0.0 && c.confirm_drift_m > 0.0 && c.confirm_drift_rad > 0.0 &&
      c.search_timeout_s > 0.0 && c.restart_turn_rad >= 0.0 && c.search_likelihood_scale > 0.0 &&
      c.search_likelihood_scale <= 1.0;
  if (!positive) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "localisation: the bins, thresholds and noise terms must be positive, "
                            "alpha_slow < alpha_fast <= 1 and uncertain_std_m < lost_std_m");
  }
  config_ = c;
  return hal::Status::success();
}

hal::Status MonteCarloLocaliser::set_map(const ObstacleMap& map) {
  map_ = nullptr;
  if (auto built = field_.build(map, config_.beam); !built) return built;
  map_ = &map;
  initialised_ = false;
  health_ = LocaliserHealth::kNone;
  search_ = GlobalSearch::kNone;
  return hal::Status::success();
}

void MonteCarloLocaliser::set_pose(const PlanarPose& pose, double std_xy_m, double std_yaw_rad,
                                   const PlanarPose& odometry) {
  odometry_at_update_ = odometry;
  count_ = config_.max_particles;
  for (std::uint32_t k = 0; k < count_; ++k) {
    particles_[k] = {pose.x_m + std_xy_m * random_.normal(), pose.y_m + std_xy_m * random_.normal(),
                     wrap_angle(pose.yaw_rad + std_yaw_rad * random_.normal()), 0.0};
    weights_[k] = 1.0 / count_;
  }
  estimate_ = pose;
  covariance_ = {std_xy_m * std_xy_m, 0.0, std_xy_m * std_xy_m, std_yaw_rad * std_yaw_rad};
  w_slow_ = w_fast_ = 0.0;
  initialised_ = true;
  weigh_next_scan_ = true;
  search_ = GlobalSearch::kNone;
  estimate_and_judge(0);
}

void MonteCarloLocaliser::spread(const PlanarPose& odometry, hal::TimeNs now_ns) {
  search_started_ns_ = now_ns;
  scatter(odometry);
}

void MonteCarloLocaliser::scatter(const PlanarPose& odometry) {
  odometry_at_update_ = odometry;
  count_ = kMaxParticles;  // all of them: KLD-sampling keeps as many as the scan leaves alike
  std::uint32_t n = 0;
  for (std::uint32_t k = 0; k < count_; ++k) {
    if (random_free_pose(particles_[n])) ++n;
  }
  count_ = std::max<std::uint32_t>(n, 1);
  for (std::uint32_t k = 0; k < count_; ++k) weights_[k] = 1.0 / count_;
  w_slow_ = w_fast_ = 0.0;
  initialised_ = true;
  weigh_next_scan_ = true;
  search_ = GlobalSearch::kSearching;
  searched_turn_rad_ = 0.0;
  estimate_and_judge(0);
  health_ = LocaliserHealth::kLost;
}

bool MonteCarloLocaliser::random_free_pose(Particle& p) {
  if (map_ == nullptr) return false;
  // Rejection over the map's rectangle: a bounded number of tries, enough for any map whose free
  // space is a tenth of it (a miss then is under 1e-4).
  const double w = map_->width() * map_->resolution_m(), h = map_->height() * map_->resolution_m();
  for (int attempt = 0; attempt < 100; ++attempt) {
    const double x = map_->origin_x_m() + random_.uniform() * w;
    const double y = map_->origin_y_m() + random_.uniform() * h;
    if (!map_->blocked_at(x, y)) {
      p = {x, y, random_.uniform(-std::numbers::pi, std::numbers::pi), 0.0};
      return true;
    }
  }
  return false;
}

bool MonteCarloLocaliser::moved_enough(const PlanarPose& odometry) const {
  return std::hypot(odometry.x_m - odometry_at_update_.x_m,
                    odometry.y_m - odometry_at_update_.y_m) >= config_.update_distance_m ||
         std::fabs(wrap_angle(odometry.yaw_rad - odometry_at_update_.yaw_rad)) >=
             config_.update_angle_rad;
}

bool MonteCarloLocaliser::update(const PlanarPose& odometry, hal::TimeNs now_ns,
                                 const hal::LidarScan& scan, bool scan_is_new,
                                 const PlanarPose& lidar_mount, std::span<const ScanPoint> people) {
  if (!initialised_ || map_ == nullptr) {
    odometry_at_update_ = odometry;
    return false;
  }
  if (wants_turn() &&
      now_ns - search_started_ns_ > static_cast<hal::TimeNs>(config_.search_timeout_s * 1e9)) {
    search_ = GlobalSearch::kFailed;
  }
  const bool moved = moved_enough(odometry);
  const bool stationary_due =
      health_ != LocaliserHealth::kLocalised &&
      now_ns - last_update_ns_ >= static_cast<hal::TimeNs>(config_.stationary_update_s * 1e9);
  if (!scan_is_new || !(moved || weigh_next_scan_ || stationary_due)) return false;
  const bool stationary = !moved && !weigh_next_scan_;
  const double turned_rad = std::fabs(wrap_angle(odometry.yaw_rad - odometry_at_update_.yaw_rad));
  move(odometry, stationary);
  const std::uint32_t beams = select_beams(scan, lidar_mount, people);
  if (beams == 0) return false;  // the motion stays; nothing to weigh it by
  weigh(beams);
  estimate_and_judge(beams);
  // A search that starts afresh weighs its new particles at the next scan.
  if (!follow_search(odometry, turned_rad)) {
    // A search turns on the spot: it keeps looking elsewhere as a standing robot does.
    resample(stationary || search_ != GlobalSearch::kNone);
    weigh_next_scan_ = false;
  }
  last_update_ns_ = now_ns;
  ++updates_;
  return true;
}

void MonteCarloLocaliser::move(const PlanarPose& odometry, bool stationary) {
  const OdometryStep step = OdometryStep::between(odometry_at_update_, odometry);
  const bool omni = config_.drive == DriveModel::kOmnidirectional;
  const StepVariances v = step_variances(step, config_.motion);
  const OmniStepVariances omni_v = omni_step_variances(step, config_.motion);
  for (std::uint32_t k = 0; k < count_; ++k) {
    Particle& p = particles_[k];
    const PlanarPose from{p.x_m, p.y_m, p.yaw_rad};
    PlanarPose moved = omni ? sample_omni_motion(from, step, omni_v, random_)
                            : sample_motion(from, step, v, random_);
    if (stationary) {
      moved.x_m += config_.stationary_jitter_m * random_.normal();
      moved.y_m += config_.stationary_jitter_m * random_.normal();
      moved.yaw_rad = wrap_angle(moved.yaw_rad + config_.stationary_jitter_rad * random_.normal());
    }
    p.x_m = moved.x_m;
    p.y_m = moved.y_m;
    p.yaw_rad = moved.yaw_rad;
  }
  odometry_at_update_ = odometry;
}

std::uint32_t MonteCarloLocaliser::select_beams(const hal::LidarScan& scan, const PlanarPose& mount,
                                                std::span<const ScanPoint> people) {
  // Beams at max range say nothing in this model (as in AMCL's likelihood field): only returns,
  // and none on a person.
  const float far = std::min(scan.range_max_m, static_cast<float>(config_.beam.max_range_m));
  const double person2 = kPersonM * kPersonM;
  const auto usable = [&](std::uint32_t b) {
    if (!scan.has_return(b) || !(scan.ranges_m[b] < far)) return false;
    const double a = scan.angle_rad(b), r = scan.ranges_m[b];
    const double x = r * std::cos(a), y = r * std::sin(a);
    for (const ScanPoint& p : people) {
      const double dx = x - p.x_m, dy = y - p.y_m;
      if (dx * dx + dy * dy < person2) return false;
    }
    return true;
  };
  std::uint32_t returns = 0;
  for (std::uint32_t b = 0; b < scan.beam_count; ++b) {
    if (usable(b)) ++returns;
  }
  if (returns == 0) return 0;
  // Every stride-th return, evenly over the scan.
  const std::uint32_t stride = std::max<std::uint32_t>(1, returns / config_.beams);
  const double c = std::cos(mount.yaw_rad), s = std::sin(mount.yaw_rad);
  lidar_x_m_ = mount.x_m;
  lidar_y_m_ = mount.y_m;
  std::uint32_t seen = 0, kept = 0;
  for (std::uint32_t b = 0; b < scan.beam_count && kept < config_.beams; ++b) {
    if (!usable(b)) continue;
    if (seen++ % stride != 0) continue;
    const double a = scan.angle_rad(b), r = scan.ranges_m[b];
    const double lx = r * std::cos(a), ly = r * std::sin(a);
    beam_x_[kept] = static_cast<float>(mount.x_m + c * lx - s * ly);
    beam_y_[kept] = static_cast<float>(mount.y_m + s * lx + c * ly);
    ++kept;
  }
  return kept;
}

void MonteCarloLocaliser::weigh(std::uint32_t beams) {
  double best = -std::numeric_limits<double>::infinity();
  for (std::uint32_t k = 0; k < count_; ++k) {
    Particle& p = particles_[k];
    const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
    double log_w = 0.0;
    for (std::uint32_t b = 0; b < beams; ++b) {
      log_w += field_.log_likelihood(p.x_m + c * beam_x_[b] - s * beam_y_[b],
                                     p.y_m + s * beam_x_[b] + c * beam_y_[b]);
    }
    p.log_weight = log_w;
    best = std::max(best, log_w);
  }
  // The weights are the product of the beams' likelihoods, normalised from the best particle
  // down so that none underflows. The fit that drives recovery is the per-beam likelihood (the
  // product's geometric mean) averaged over the particles: comparable between updates whatever
  // the number of beams, and only its short and long averages' ratio matters.
  double total = 0.0, fit = 0.0;
  const double inverse_beams = 1.0 / beams;
  const double scale = search_ == GlobalSearch::kSearching ? config_.search_likelihood_scale : 1.0;
  for (std::uint32_t k = 0; k < count_; ++k) {
    weights_[k] = std::exp(scale * (particles_[k].log_weight - best));
    total += weights_[k];
    fit += std::exp(particles_[k].log_weight * inverse_beams);
  }
  for (std::uint32_t k = 0; k < count_; ++k) weights_[k] /= total;
  fit_ = fit / count_;
  if (w_slow_ == 0.0) {
    w_slow_ = w_fast_ = fit_;
  } else {
    w_slow_ += config_.alpha_slow * (fit_ - w_slow_);
    w_fast_ += config_.alpha_fast * (fit_ - w_fast_);
  }
}

void MonteCarloLocaliser::estimate_and_judge(std::uint32_t beams) {
  double x = 0, y = 0, c = 0, s = 0;
  for (std::uint32_t k = 0; k < count_; ++k) {
    const Particle& p = particles_[k];
    x += weights_[k] * p.x_m;
    y += weights_[k] * p.y_m;
    c += weights_[k] * std::cos(p.yaw_rad);
    s += weights_[k] * std::sin(p.yaw_rad);
  }
  const double yaw = std::atan2(s, c);
  PoseCovariance cov;
  for (std::uint32_t k = 0; k < count_; ++k) {
    const Particle& p = particles_[k];
    const double dx = p.x_m - x, dy = p.y_m - y, dyaw = wrap_angle(p.yaw_rad - yaw);
    cov.xx += weights_[k] * dx * dx;
    cov.xy += weights_[k] * dx * dy;
    cov.yy += weights_[k] * dy * dy;
    cov.yawyaw += weights_[k] * dyaw * dyaw;
  }
  estimate_ = {x, y, yaw};
  covariance_ = cov;
  // No scan weighed yet (a pose just set, or spread): no match to speak of. A beam matches when
  // it ends at a wall and, in a global search, did not pass through one on its way: the
  // likelihood weighs ends only, and a place like the robot's (a hall's other end) can put every
  // end on a wall while the beams cross the boxes that stand between. Not while tracking: there
  // a pose off by decimetres near a wall's end puts a few beams through it, and calling that
  // robot lost stops it where driving on lets the scan correct it.
  const bool check_paths = search_ != GlobalSearch::kNone;
  std::uint32_t matched = 0;
  const double ce = std::cos(yaw), se = std::sin(yaw);
  const double ox = x + ce * lidar_x_m_ - se * lidar_y_m_,
               oy = y + se * lidar_x_m_ + ce * lidar_y_m_;
  for (std::uint32_t b = 0; b < beams; ++b) {
    const double bx = x + ce * beam_x_[b] - se * beam_y_[b];
    const double by = y + se * beam_x_[b] + ce * beam_y_[b];
    if (field_.distance_m(bx, by) <= config_.match_distance_m &&
        !(check_paths && through_wall(ox, oy, bx, by))) {
      ++matched;
    }
  }
  match_share_ = beams > 0 ? static_cast<double>(matched) / beams : 0.0;
  const double std_m = cov.position_std_m(), std_rad = std::sqrt(cov.yawyaw);
  const bool fit_fell = w_slow_ > 0.0 && w_fast_ < config_.lost_fit_ratio * w_slow_;
  // Before any scan (a pose just set) the spread alone judges.
  const bool weighed = beams > 0;
  if (std_m > config_.lost_std_m || fit_fell || (weighed && match_share_ < config_.lost_match)) {
    health_ = LocaliserHealth::kLost;
  } else if (std_m > config_.uncertain_std_m || std_rad > config_.uncertain_std_rad ||
             (weighed && match_share_ < config_.localised_match)) {
    health_ = LocaliserHealth::kUncertain;
  } else {
    health_ = LocaliserHealth::kLocalised;
  }
}

bool MonteCarloLocaliser::estimate_agrees(const PlanarPose& pose, const PlanarPose& odometry_then,
                                          const PlanarPose& odometry_now) const {
  const PlanarPose expected = OdometryStep::between(odometry_then, odometry_now).applied_to(pose);
  return std::hypot(estimate_.x_m - expected.x_m, estimate_.y_m - expected.y_m) <=
             config_.confirm_drift_m &&
         std::fabs(wrap_angle(estimate_.yaw_rad - expected.yaw_rad)) <= config_.confirm_drift_rad;
}

bool MonteCarloLocaliser::follow_search(const PlanarPose& odometry, double turned_rad) {
  const bool localised = health_ == LocaliserHealth::kLocalised;
  switch (search_) {
    case GlobalSearch::kNone:
      return false;
    case GlobalSearch::kFailed:
      break;
    case GlobalSearch::kConfirming:
      if (!localised || !estimate_agrees(candidate_, candidate_odometry_, odometry)) {
        // The turn showed the candidate wrong: the cloud is round it, so the search starts afresh.
        ++rejected_candidates_;
        scatter(odometry);
        return true;
      }
      turned_since_candidate_rad_ += turned_rad;
      if (turned_since_candidate_rad_ >= config_.confirm_turn_rad) {
        search_ = GlobalSearch::kNone;
        ++confirmed_searches_;
        return false;  // the health stands: localised
      }
      break;
    case GlobalSearch::kSearching:
      if (localised) {
        if (config_.confirm_turn_rad <= 0.0) {  // no turn asked for: the first fix is taken
          search_ = GlobalSearch::kNone;
          ++confirmed_searches_;
          return false;
        }
        search_ = GlobalSearch::kConfirming;
        candidate_ = estimate_;
        candidate_odometry_ = odometry;
        turned_since_candidate_rad_ = 0.0;
        break;
      }
      // A cloud that a long turn has not brought to a candidate has settled where the scan fits
      // only in part (a place like the robot's, seen from most headings): it starts afresh.
      searched_turn_rad_ += turned_rad;
      if (config_.restart_turn_rad > 0.0 && searched_turn_rad_ >= config_.restart_turn_rad) {
        ++restarts_;
        scatter(odometry);
        return true;
      }
      break;
  }
  // Nothing confirmed (or the search gave up): not a pose to drive on.
  health_ = LocaliserHealth::kLost;
  return false;
}

bool MonteCarloLocaliser::through_wall(double x0_m, double y0_m, double x1_m, double y1_m) const {
  const double length = std::hypot(x1_m - x0_m, y1_m - y0_m);
  const double stop = length - config_.match_distance_m;  // the end's own wall is no crossing
  if (!(stop > 0.0)) return false;
  const double ux = (x1_m - x0_m) / length, uy = (y1_m - y0_m) / length;
  // Free space is crossed in strides of the likelihood field's distance to the nearest face (a
  // stored distance is its cell centre's: a point of the cell may be up to 0.75 of a cell
  // nearer), and near a face in steps of half a fine cell, so that no wall a pixel thick is
  // stepped over.
  const double slack = 0.75 * field_.cell_m(), step = 0.5 * LikelihoodField::kFineM;
  const double to_pixel = 1.0 / map_->resolution_m();
  bool inside = false;
  for (double t = 0.0; t < stop;) {
    const double px = x0_m + ux * t, py = y0_m + uy * t;
    const double gx = (px - map_->origin_x_m()) * to_pixel;
    const double gy = (py - map_->origin_y_m()) * to_pixel;
    const bool on_map = gx >= 0.0 && gy >= 0.0 && gx < map_->width() && gy < map_->height();
    if (on_map && map_->state(static_cast<std::uint32_t>(gx), static_cast<std::uint32_t>(gy)) !=
                      PixelState::kFree) {
      inside = true;
      t += step;
    } else {
      if (inside) return true;  // in and out again: through
      t += std::max(step, field_.distance_m(px, py) - slack);
    }
  }
  return false;
}

std::uint32_t MonteCarloLocaliser::kld_count() {
  // Fox's sampling loop, counting only: samples drawn by weight until the bound for the bins
  // they occupy is met. Low-variance resampling then draws that many (it needs the count first).
  bins_.clear();
  double total = 0.0;
  for (std::uint32_t k = 0; k < count_; ++k) cumulative_[k] = total += weights_[k];
  std::uint32_t n = 0;
  double bound = config_.min_particles;
  const std::uint32_t most =
      search_ == GlobalSearch::kSearching ? config_.search_max_particles : config_.max_particles;
  while (n < most && (n < config_.min_particles || n < bound)) {
    // A draw by weight: the first particle whose cumulative weight passes u.
    const double u = random_.uniform() * total;
    const double* at = std::upper_bound(cumulative_.data(), cumulative_.data() + count_, u);
    const Particle& p = particles_[std::min<std::uint32_t>(
        static_cast<std::uint32_t>(at - cumulative_.data()), count_ - 1)];
    if (bins_.insert(p.x_m, p.y_m, p.yaw_rad, config_.bin_xy_m, config_.bin_yaw_rad)) {
      bound = kld_sample_bound(bins_.occupied(), config_.kld_epsilon, config_.kld_z);
    }
    ++n;
  }
  return n;
}

void MonteCarloLocaliser::resample(bool inject_when_unmatched) {
  const std::uint32_t m = kld_count();
  // Augmented MCL (Table 8.3): random poses in the measure that the recent fit fell below the
  // long-run one.
  double p_random = std::max(0.0, 1.0 - w_fast_ / w_slow_);
  if (inject_when_unmatched && match_share_ < config_.localised_match) {
    p_random = std::max(p_random, config_.unmatched_random_share);
  }
  // Low-variance resampling (Table 4.4): one random offset, m evenly spaced pointers.
  const double step = 1.0 / m;
  double pointer = random_.uniform() * step, cumulative = weights_[0];
  std::uint32_t k = 0;
  for (std::uint32_t n = 0; n < m; ++n) {
    const double target = pointer + n * step;
    while (target > cumulative && k + 1 < count_) cumulative += weights_[++k];
    next_[n] = particles_[k];
    if (p_random > 0.0 && random_.bernoulli(p_random) && random_free_pose(next_[n])) {
      ++random_particles_;
    }
  }
  count_ = m;
  for (std::uint32_t n = 0; n < m; ++n) {
    particles_[n] = next_[n];
    weights_[n] = 1.0 / m;
  }
}

}  // namespace socnav::planner
