#include "socnav/perception/leg_detector.hpp"

#include <cmath>

namespace socnav::perception {

const char* to_string(LegPattern pattern) {
  switch (pattern) {
    case LegPattern::kLegsApart:
      return "LA";
    case LegPattern::kForwardStraddle:
      return "FS";
    case LegPattern::kSingleLeg:
      return "SL";
  }
  return "?";
}

bool LegDetector::is_leg(const Segment& s) const {
  return s.last - s.first + 1u >= config_.min_beams && s.width_m >= config_.leg_width_min_m &&
         s.width_m <= config_.leg_width_max_m;
}

bool LegDetector::likely_pair(const Segment& a, const Segment& b) const {
  return 0.5f * (a.leg_probability + b.leg_probability) >= config_.leg_probability_min;
}

void LegDetector::add(LegDetection& out, float x, float y, LegPattern pattern, float confidence) {
  if (!out.people.try_push_back(PersonCandidate{x, y, pattern, confidence})) ++out.dropped;
}

void LegDetector::split(const hal::LidarScan& scan) {
  segments_.clear();
  const std::uint32_t n = std::min(scan.beam_count, hal::LidarScan::kMaxBeams);
  // A beam without a return reads as far away, so a leg in front of open space still has edges.
  const float far = scan.range_max_m + 1.0f;
  const auto raw = [&](std::uint32_t i) { return scan.has_return(i) ? scan.ranges_m[i] : far; };
  // A median of three removes lone false returns (dust, a mixed pixel at an edge, clutter)
  // and keeps every edge of two beams or more.
  for (std::uint32_t i = 0; i < n; ++i) {
    const float a = raw(i > 0 ? i - 1 : i), b = raw(i), c = raw(i + 1 < n ? i + 1 : i);
    range_[i] = config_.median_filter ? std::max(std::min(a, b), std::min(std::max(a, b), c)) : b;
    const float angle = scan.angle_rad(i);
    px_[i] = range_[i] * std::cos(angle);
    py_[i] = range_[i] * std::sin(angle);
  }
  const auto has_return = [&](std::uint32_t i) { return range_[i] < far; };
  const auto range = [&](std::uint32_t i) { return range_[i]; };
  auto& px = px_;
  auto& py = py_;
  // Segments: runs of beams with returns and no jump between neighbours.
  for (std::uint32_t i = 0; i < n;) {
    if (!has_return(i)) {
      ++i;
      continue;
    }
    std::uint32_t j = i;
    while (j + 1 < n && has_return(j + 1) && std::fabs(range(j + 1) - range(j)) <= config_.jump_m)
      ++j;
    Segment s;
    s.first = static_cast<std::uint16_t>(i);
    s.last = static_cast<std::uint16_t>(j);
    const std::uint32_t count = j - i + 1;
    const float before = i == 0 ? 3.0f : range(i - 1) - range(i);
    const float after = j + 1 >= n ? 3.0f : range(j + 1) - range(j);
    s.features = segment_features(&px[i], &py[i], count, before, after);
    float sx = 0.0f, sy = 0.0f;
    for (std::uint32_t k = i; k <= j; ++k) {
      sx += px[k];
      sy += py[k];
    }
    s.x_m = sx / static_cast<float>(count);
    s.y_m = sy / static_cast<float>(count);
    s.range_m = std::hypot(s.x_m, s.y_m);
    s.width_m = std::hypot(px[j] - px[i], py[j] - py[i]);
    s.nearer_than_left = i == 0 || range(i - 1) > range(i) + config_.jump_m;
    s.nearer_than_right = j + 1 >= n || range(j + 1) > range(j) + config_.jump_m;
    s.leg_probability = config_.classifier != nullptr && count >= 2
                            ? config_.classifier->probability(s.features)
                            : 1.0f;
    if (!segments_.try_push_back(s)) break;  // a scan of more segments than beams/2 is noise
    i = j + 1;
  }
}

void LegDetector::detect(const hal::LidarScan& scan, LegDetection& out) {
  out.people.clear();
  out.dropped = 0;
  split(scan);
  out.segments = static_cast<std::uint32_t>(segments_.size());
  const auto point = [&](std::uint32_t i, float& x, float& y) {
    x = px_[i];
    y = py_[i];
  };

  const auto close = [&](const Segment& s) { return s.range_m <= config_.max_range_m; };
  const auto gap = [&](const Segment& a, const Segment& b) {
    float ax = 0.0f, ay = 0.0f, bx = 0.0f, by = 0.0f;
    point(a.last, ax, ay);
    point(b.first, bx, by);
    return std::hypot(bx - ax, by - ay);
  };
  const std::size_t count = segments_.size();
  // LA: two legs, each standing out from what lies behind, side by side. Between them the scan
  // sees past them: open space (no segment) or one piece of the background.
  for (std::size_t k = 0; k + 1 < count; ++k) {
    Segment& a = segments_[k];
    if (a.used || !close(a) || !is_leg(a) || !a.nearer_than_left || !a.nearer_than_right) continue;
    for (std::size_t next = k + 1; next <= k + 2 && next < count; ++next) {
      Segment& b = segments_[next];
      if (next == k + 2) {
        const Segment& between = segments_[k + 1];
        if (between.range_m <= a.range_m || between.range_m <= b.range_m) break;
      }
      if (b.used || !close(b) || !is_leg(b) || !b.nearer_than_left || !b.nearer_than_right)
        continue;
      if (gap(a, b) > config_.legs_gap_max_m || !likely_pair(a, b)) break;
      a.used = b.used = true;
      add(out, 0.5f * (a.x_m + b.x_m), 0.5f * (a.y_m + b.y_m), LegPattern::kLegsApart, 1.0f);
      break;
    }
  }
  // FS: two legs touching in the scan, one nearer: the range steps down from the background to
  // the far leg and down again to the near one (or the mirror image), then back up.
  for (std::size_t k = 0; k + 1 < count; ++k) {
    Segment& a = segments_[k];
    Segment& b = segments_[k + 1];
    if (a.used || b.used || !close(a) || !close(b)) continue;
    // Adjacent beams (one occludes the other), and the pair stands out on both outer sides.
    if (a.last + 1u != b.first || !a.nearer_than_left || !b.nearer_than_right) continue;
    const Segment& near = a.range_m < b.range_m ? a : b;
    const Segment& far = a.range_m < b.range_m ? b : a;
    if (!is_leg(near) || far.width_m > config_.leg_width_max_m || !likely_pair(a, b) ||
        far.range_m - near.range_m > config_.legs_gap_max_m) {
      continue;
    }
    a.used = b.used = true;
    add(out, 0.5f * (a.x_m + b.x_m), 0.5f * (a.y_m + b.y_m), LegPattern::kForwardStraddle, 1.0f);
  }
  // SL: one segment standing out on both sides, one leg to two legs wide.
  for (std::size_t k = 0; k < count; ++k) {
    Segment& s = segments_[k];
    if (s.used || !close(s) || !s.nearer_than_left || !s.nearer_than_right) continue;
    if (s.last - s.first + 1u < config_.min_beams || s.width_m < config_.leg_width_min_m ||
        s.width_m > config_.together_width_max_m) {
      continue;
    }
    if (s.leg_probability < config_.leg_probability_min) continue;
    s.used = true;
    add(out, s.x_m, s.y_m, LegPattern::kSingleLeg, 0.5f);
  }
}

}  // namespace socnav::perception
