#include "scan_file.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace socnav::app {

ScanFile::~ScanFile() {
  if (file_ != nullptr) std::fclose(file_);
}

bool ScanFile::open(const char* path) {
  file_ = std::fopen(path, "r");
  return file_ != nullptr;
}

bool ScanFile::next(hal::LidarScan& out, double& time) {
  while (file_ != nullptr && std::fgets(line_.data(), static_cast<int>(line_.size()), file_)) {
    if (line_[0] == '#') {
      for (const char* key : {"frame_id=", "frame "}) {
        const char* at = std::strstr(line_.data(), key);
        char name[64] = {};
        if (at != nullptr && std::sscanf(at + std::strlen(key), "%63[^ ,\n]", name) == 1)
          frame_ = name;
      }
      continue;
    }
    char* cursor = line_.data();
    time = std::strtod(cursor, &cursor);
    (void)std::strtod(cursor, &cursor);  // the sensor computer's stamp: another clock
    (void)std::strtoul(cursor, &cursor, 10);
    const double angle_min = std::strtod(cursor, &cursor);
    const double increment = std::strtod(cursor, &cursor);
    const double range_min = std::strtod(cursor, &cursor);
    const double range_max = std::strtod(cursor, &cursor);
    const unsigned long n = std::strtoul(cursor, &cursor, 10);
    if (n == 0 || n > hal::LidarScan::kMaxBeams || !(increment > 0.0) || !(range_max > 0.0)) {
      ++malformed_;
      continue;
    }
    out.beam_count = static_cast<std::uint32_t>(n);
    out.angle_min_rad = static_cast<float>(angle_min);
    out.angle_increment_rad = static_cast<float>(increment);
    out.range_min_m = static_cast<float>(std::max(range_min, 0.001));
    out.range_max_m = static_cast<float>(range_max);
    bool complete = true;
    for (unsigned long i = 0; i < n; ++i) {
      char* before = cursor;
      const float r = std::strtof(cursor, &cursor);
      if (cursor == before) complete = false;
      out.ranges_m[i] = r > 0.0f && std::isfinite(r) ? r : hal::LidarScan::kNoReturn;
    }
    if (!complete) {
      ++malformed_;
      continue;
    }
    return true;
  }
  return false;
}

}  // namespace socnav::app
