#pragma once
// Recorded laser scans as text, one per line, in the layout the data folder uses:
//   time stamp seq angle_min angle_increment range_min range_max n r_0 ... r_{n-1}
// with '#' comment lines (one may name the frame: "frame_id=NAME" or "frame NAME"); a range of 0
// (or nan, inf) is a beam without a return. For the evaluation and training programs.
#include <cstdio>
#include <string>
#include <vector>

#include "socnav/hal/lidar_scan.hpp"

namespace socnav::app {

class ScanFile {
 public:
  ~ScanFile();
  bool open(const char* path);
  // The next scan into `out` and its first column (the bag time or scan index); false at the end.
  // Malformed lines are skipped and counted.
  bool next(hal::LidarScan& out, double& time);
  const std::string& frame() const { return frame_; }
  std::size_t malformed() const { return malformed_; }

 private:
  std::FILE* file_ = nullptr;
  std::vector<char> line_ = std::vector<char>(1 << 16);
  std::string frame_;
  std::size_t malformed_ = 0;
};

}  // namespace socnav::app
