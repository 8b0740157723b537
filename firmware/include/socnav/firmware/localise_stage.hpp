#pragma once
// localise: Monte Carlo localisation on the navigation map (planner/localisation). It re-anchors
// the map frame at each of the localiser's updates, so that the pose the belief, the planner and
// the follower read this cycle is the odometry carried from the latest estimate, and it tells the
// supervisor when the robot is lost. Off (localisation.enabled: false), or before a map, the
// pose is odometry from the initial pose, as it always was.
#include <cstdint>

#include "socnav/firmware/config.hpp"
#include "socnav/firmware/map_frame.hpp"
#include "socnav/firmware/sensor_snapshot.hpp"
#include "socnav/firmware/stage_hook.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/hal/static_vector.hpp"
#include "socnav/perception/laser_people.hpp"
#include "socnav/perception/pose2.hpp"
#include "socnav/planner/monte_carlo_localiser.hpp"
#include "socnav/planner/navigation.hpp"

namespace socnav::firmware {

// The stage's output, for the status, the telemetry and the reports.
struct LocalisationStatus {
  bool active = false;  // enabled, with a map
  planner::LocaliserHealth health = planner::LocaliserHealth::kNone;
  double position_std_m = 0.0;
  double heading_std_rad = 0.0;
  double match_share = 0.0;
  std::uint32_t particles = 0;
  std::uint64_t updates = 0;
  planner::GlobalSearch search = planner::GlobalSearch::kNone;
  std::uint64_t lost_cycles = 0;  // cycles this run in which the robot was lost
};

class LocaliseStage final : public StageHook {
 public:
  // The stage writes the snapshot's map pose (`snapshot.odometry`) and the lost flag of its
  // status, after the sense stage and before the planners read them.
  // The legs the legs stage found in this scan, and the tracker's people, are not the map: their
  // beams are left out. A crowd round the robot hides its legs from the detector (legs merge,
  // and one person's hide another's); the tracks keep them.
  LocaliseStage(SensorSnapshot& snapshot, MapFrame& frame, const planner::Navigation& navigation,
                const perception::LaserPeople& people)
      : snapshot_(snapshot), frame_(frame), navigation_(navigation), people_(people) {}

  // Initialisation: the configuration and where the lidar sits on the base.
  hal::Status configure(const LocalisationConfig& config, const perception::Pose2& lidar_mount);
  // Initialisation: the likelihood field of the navigation map, when the map is new since the
  // last call (heap scratch for the distance transform; never in a cycle).
  hal::Status prepare_map();
  // A new run: the particles wait for the next anchor of the map frame.
  void reset();
  // Global localisation: the particles spread over the map's free space at the next cycle, and
  // the base turns on the spot (search_turn_radps) until the localiser has confirmed a place.
  void request_global() { global_requested_ = true; }

  void run(const CycleContext& ctx) override;

  const LocalisationStatus& status() const { return status_; }
  const planner::MonteCarloLocaliser& localiser() const { return localiser_; }

 private:
  SensorSnapshot& snapshot_;
  MapFrame& frame_;
  const planner::Navigation& navigation_;
  const perception::LaserPeople& people_;
  hal::StaticVector<planner::MonteCarloLocaliser::ScanPoint,
                    perception::LegDetection::kMaxCandidates +
                        perception::PersonTracker::kMaxTracks>
      people_points_;
  LocalisationConfig config_;
  perception::Pose2 lidar_mount_;
  planner::MonteCarloLocaliser localiser_;
  std::uint32_t map_version_ = 0;  // of the map the field was built from (0: none)
  std::uint32_t frame_version_ = 0;
  bool following_frame_ = false;  // the particles were set from the map frame's anchor
  bool global_requested_ = false;
  LocalisationStatus status_;
};

}  // namespace socnav::firmware
