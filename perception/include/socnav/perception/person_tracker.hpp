#pragma once
// Multi-person tracking: one constant-velocity Kalman filter per person, state (x, y, vx, vy) in
// a fixed (odometry) frame, as the paper's section III-C.4 describes after Leigh et al. (ICRA
// 2015). Each scan: predict every track to the scan's time; gate detections by the Mahalanobis
// distance of the innovation; assign by global nearest neighbour (the Hungarian method on the
// gated squared distances); correct; start a tentative track from each detection left over;
// confirm a track after `confirm_hits` updates (and, if asked, once it has moved
// `confirm_travel_m` from where it started: Leigh et al.'s test that tells a walking person from
// a chair); drop it when it has not been seen for `delete_after_s` (a tentative one after
// `tentative_delete_after_s`). Ids are never reused.
#include <Eigen/Core>
#include <cstdint>

#include "socnav/hal/static_vector.hpp"
#include "socnav/hal/time.hpp"
#include "socnav/perception/hungarian.hpp"

namespace socnav::perception {

struct TrackerConfig {
  double acceleration_sigma_mps2 = 1.5;  // white-noise acceleration of a walking person
  double measurement_sigma_m = 0.10;     // a leg pair's centre, two legs seen
  double gate_chi2 = 9.21;               // 99 % of a 2-D innovation
  double initial_speed_sigma_mps = 1.0;  // a new track's velocity is unknown
  std::uint32_t confirm_hits = 3;
  // A tentative track is confirmed only once its estimate has been this far from its birth
  // point (0: at once). Furniture legs look like people's legs scan by scan; only people walk.
  // Leigh et al. (ICRA 2015) start a person after the two legs travelled 0.5 m together.
  double confirm_travel_m = 0.0;
  double delete_after_s = 1.0;
  // A tentative track unseen this long is dropped (0: at its first miss). A walker must be
  // followed for a second or so before confirm_travel_m can confirm them, through the scans
  // where their legs were not found.
  double tentative_delete_after_s = 0.0;
  double max_position_sigma_m = 1.5;  // a track this unsure is dropped
  // A track starts only from a detection at least this sure (two legs seen, not one blob);
  // weaker ones only update tracks that exist.
  double birth_min_confidence = 0.75;
  // Births only where the lidar has seen through before (Leigh et al. 2015): at least this many
  // beams crossed the detection's cell (FreeSpaceGrid); a detection the camera confirmed carries
  // no count and may start anywhere. 0: anywhere. kLeighFreeSpaceBeams is their test in beams.
  std::uint32_t birth_min_free_beams = 0;
};

// Leigh et al.'s tracker starts a person only where their local occupancy grid says
// "free" with probability above 1 - 0.06 (in_free_space_threshold). Their grid starts a cell at
// 0.5 and counts each beam through it as evidence 0.4 of occupancy (FREE_SPACE), in log-odds
// ln(0.4 / 0.6) a beam. ln(0.06 / 0.94) / ln(0.4 / 0.6) = 6.79: seven beams take a cell below
// the threshold from its prior (a hit between them would undo some; FreeSpaceGrid keeps no
// hits, so this is the count with none).
inline constexpr std::uint32_t kLeighFreeSpaceBeams = 7;

struct Detection {
  double x_m = 0.0;  // in the tracking frame
  double y_m = 0.0;
  double confidence = 1.0;                // 0..1: the measurement noise is scaled by 1 / confidence
  std::uint32_t free_beams = 0xFFFFFFFF;  // beams that crossed its cell before (unknown: many)
  bool camera_seen = false;               // the camera saw a person here (PersonCandidate)
};

struct Track {
  std::uint32_t id = 0;
  Eigen::Vector4d state = Eigen::Vector4d::Zero();  // x, y, vx, vy
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();
  Eigen::Vector2d birth = Eigen::Vector2d::Zero();  // where it started
  double travelled_m = 0.0;                         // the farthest its estimate has been from there
  hal::TimeNs last_update_ns = 0;
  std::uint32_t hits = 0;
  bool confirmed = false;
  bool updated = false;         // in the last step
  std::int16_t detection = -1;  // which of the last step's detections updated it (-1: none)
};

class PersonTracker {
 public:
  static constexpr std::size_t kMaxTracks = 48;
  static constexpr std::size_t kMaxDetections = 64;

  explicit PersonTracker(const TrackerConfig& config = {}) : config_(config) {}
  void reset() {
    tracks_.clear();
    next_id_ = 1;
    time_ns_ = 0;
    started_ = false;
  }

  // One scan's detections at `stamp_ns`. Extra detections beyond the capacities are counted.
  void step(hal::TimeNs stamp_ns, const Detection* detections, std::size_t count);

  const hal::StaticVector<Track, kMaxTracks>& tracks() const { return tracks_; }
  // The id the next new track gets: one more than the tracks born so far.
  std::uint32_t next_id() const { return next_id_; }
  const TrackerConfig& config() const { return config_; }
  std::uint64_t dropped_detections() const { return dropped_detections_; }
  std::uint64_t births_refused() const { return births_refused_; }

 private:
  void predict(Track& track, double dt) const;
  void correct(Track& track, const Detection& d, hal::TimeNs stamp_ns) const;
  double gated_distance(const Track& track, const Detection& d) const;

  TrackerConfig config_;
  hal::StaticVector<Track, kMaxTracks> tracks_;
  Assignment<kMaxDetections> assignment_;
  std::array<bool, kMaxDetections> detection_used_{};
  std::uint32_t next_id_ = 1;
  hal::TimeNs time_ns_ = 0;
  bool started_ = false;
  std::uint64_t dropped_detections_ = 0;
  std::uint64_t births_refused_ = 0;
};

}  // namespace socnav::perception
