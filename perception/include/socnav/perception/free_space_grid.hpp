#pragma once
// Where the lidar has seen through: a square grid round the sensor, in the tracking frame, that
// counts the beams that crossed each cell (saturating). Leigh et al. (ICRA 2015) start a track only
// in space seen free before: a chair's legs look like a person's to any leg detector, but no beam
// ever passes through the chair, while a person walks into space that was empty a moment ago.
// The price, which they accept too, is that someone standing still since the first scan is not
// tracked until they move.
#include <array>
#include <cstdint>

#include "socnav/hal/lidar_scan.hpp"
#include "socnav/perception/pose2.hpp"

namespace socnav::perception {

class FreeSpaceGrid {
 public:
  static constexpr int kSide = 320;  // cells: 32 m at 0.1 m
  static constexpr double kCellM = 0.1;
  // A beam marks the cells it crossed up to this short of its echo (the echo's own surface).
  static constexpr double kEchoMarginM = 0.25;
  static constexpr double kMaxFreeRangeM = 10.0;  // beyond, a beam is too wide to vouch for a cell

  void reset();
  // Counts the cells each beam of `scan` crossed, with the sensor at `sensor` (tracking frame).
  // The grid is centred on the sensor at the first scan and moved by whole cells when the sensor
  // nears its edge (what falls off is forgotten).
  void integrate(const hal::LidarScan& scan, const Pose2& sensor);
  // Beams that went through the cell at (x, y), tracking frame; 0 outside the grid.
  std::uint8_t free_count(double x_m, double y_m) const;

 private:
  bool cell_of(double x_m, double y_m, int& i, int& j) const;
  void recentre(double x_m, double y_m);

  bool anchored_ = false;
  int origin_i_ = 0;  // world cell index of the grid's cell (0, 0)
  int origin_j_ = 0;
  std::array<std::uint8_t, kSide * kSide> counts_{};  // row i (x), column j (y)
};

}  // namespace socnav::perception
