#pragma once
// The laser path scored on real pedestrians' motion: people of a recorded trajectory file (the
// ETH/UCY layout "frame person x y", 10 frames = 0.4 s) walk the simulated world in front of a
// standing UST-20LX; their legs are ray-cast into scans, clutter (false returns on a share of the
// beams) is added, and the tracks from legs and Kalman filters are compared with where the
// people really were (CLEAR MOT). An evaluation tool: it allocates and reads files.
#include <cstdint>
#include <string>
#include <vector>

#include "socnav/firmware/config.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/perception/clear_mot.hpp"

namespace socnav::firmware {

struct TrajectoryPoint {
  double time_s = 0.0;
  std::uint32_t person = 0;
  double x_m = 0.0;
  double y_m = 0.0;
};

enum class TrajectoryLayout : std::uint8_t {
  kFramePersonXY,  // "frame person x y" (the Social-GAN files)
  kObsmat,         // "frame person x z y vx vz vy" (the original BIWI/EWAP obsmat.txt)
};

// Reads trajectory rows (tabs or spaces); frame_period_s is the time of one frame.
hal::Result<std::vector<TrajectoryPoint>> load_trajectories(
    const char* path, double frame_period_s,
    TrajectoryLayout layout = TrajectoryLayout::kFramePersonXY);

struct TrajectoryEvalOptions {
  double clutter = 0.0;         // share of beams replaced by a false return
  double duration_s = 0.0;      // from the first row; 0: to the file's last row
  double sensor_range_m = 8.0;  // people farther than this are not scored
  double cycle_s = 0.1;         // the loop's period: one scan per cycle
  std::uint64_t seed = 1;
  std::uint32_t birth_min_free_beams = PerceptionConfig{}.birth_free_beams;  // the loop's
};

struct TrajectoryEvalResult {
  perception::MotCounts counts;
  // In a crowd most misses are people hidden behind others: the people at least three beams
  // reached (a return within 0.3 m of them), and how many of those a track was within 0.75 m of.
  std::uint64_t visible = 0;
  std::uint64_t visible_tracked = 0;
  double visible_recall() const {
    return visible == 0 ? 0.0 : static_cast<double>(visible_tracked) / static_cast<double>(visible);
  }
  std::uint32_t people = 0;  // in the file's window
  double sensor_x_m = 0.0;   // where the lidar stood (the centre of the people's area)
  double sensor_y_m = 0.0;
};

TrajectoryEvalResult evaluate_laser_path(const std::vector<TrajectoryPoint>& points,
                                         const TrajectoryEvalOptions& options);

}  // namespace socnav::firmware
