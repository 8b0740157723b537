// laser_eval: the laser path (leg detection and tracking) over a recorded scan file, scored
// against hand-annotated people with CLEAR MOT (0.75 m match threshold). Reads the layout of the
// Leigh et al. (ICRA 2015) benchmarks as extracted into ../shared/data/laser_people/: scans.txt,
// ground_truth_people.csv, and beside them odom.csv and tf_first_seen.txt (the sensor's mount),
// which let the tracker work in the odometry frame while the robot moves.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "scan_file.hpp"
#include "socnav/firmware/firmware.hpp"
#include "socnav/firmware/json_writer.hpp"
#include "socnav/hal/clock.hpp"
#include "socnav/perception/clear_mot.hpp"
#include "socnav/perception/laser_people.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace hal = socnav::hal;
namespace pc = socnav::perception;
namespace fw = socnav::firmware;

constexpr CliOption kOptions[] = {
    {"scans", "FILE",
     "scans.txt: bag_time stamp seq angle_min increment range_min range_max n r..."},
    {"truth", "FILE", "ground_truth_people.csv: bag_time,person_id,x,y in the scan's frame"},
    {"odom", "FILE",
     "odom.csv beside the scans (default: found there; none: track in the scan frame)"},
    {"threshold", "M", "CLEAR MOT match threshold in metres (default 0.75)"},
    {"free-births", "N",
     "start tracks only where N beams saw through before (default the loop's, "
     "perception.birth_free_beams: 7, Leigh et al.'s test; 0: anywhere)"},
    {"confirm-travel", "M",
     "confirm a track once it has moved M metres (default the loop's, 0; Leigh et al.: 0.5)"},
    {"tentative-s", "S",
     "keep an unconfirmed track S seconds unseen (default the loop's, 0: not at all)"},
    {"leg-probability", "P",
     "the classifier's P(leg) a segment needs (default the loop's; 0: size alone)"},
    {"min-angle", "DEG",
     "score only people and tracks at bearings from DEG (default -135; the benchmark: -80)"},
    {"max-angle", "DEG", "... to DEG in the scan's frame (default 135; the benchmark: 12)"},
    {"occluded", nullptr, "also score tracks not seen in the last scan (the benchmark does not)"},
    {"json", "FILE", "write the figures to FILE"},
};

struct Stamped {
  double t = 0.0;
  pc::Pose2 pose;
};

struct TruthRow {
  double t = 0.0;
  std::uint32_t id = 0;
  double x = 0.0, y = 0.0;
};

std::string sibling(const char* path, const char* name) {
  std::string dir(path);
  const std::size_t slash = dir.rfind('/');
  dir = slash == std::string::npos ? std::string() : dir.substr(0, slash + 1);
  return dir + name;
}

// Odometry poses, and the pose at any time between them (linear, the shorter way round in yaw).
class Trajectory {
 public:
  bool load(const std::string& path, std::string& error) {
    std::FILE* in = std::fopen(path.c_str(), "r");
    if (in == nullptr) {
      error = path + ": cannot open";
      return false;
    }
    char line[512];
    while (std::fgets(line, sizeof line, in)) {
      if (line[0] == '#' || line[0] == 'b') continue;  // comments and the header
      Stamped s;
      double stamp = 0.0;
      if (std::sscanf(line, "%lf,%lf,%lf,%lf,%lf", &s.t, &stamp, &s.pose.x_m, &s.pose.y_m,
                      &s.pose.yaw_rad) == 5) {
        poses_.push_back(s);
      }
    }
    std::fclose(in);
    if (poses_.size() < 2) error = path + ": fewer than two poses";
    return poses_.size() >= 2;
  }
  bool empty() const { return poses_.empty(); }
  pc::Pose2 at(double t) const {
    if (poses_.empty()) return {};
    if (t <= poses_.front().t) return poses_.front().pose;
    if (t >= poses_.back().t) return poses_.back().pose;
    while (cursor_ + 1 < poses_.size() && poses_[cursor_ + 1].t < t) ++cursor_;
    while (cursor_ > 0 && poses_[cursor_].t > t) --cursor_;
    const Stamped& a = poses_[cursor_];
    const Stamped& b = poses_[cursor_ + 1];
    const double f = (t - a.t) / std::max(1e-9, b.t - a.t);
    pc::Pose2 p;
    p.x_m = a.pose.x_m + f * (b.pose.x_m - a.pose.x_m);
    p.y_m = a.pose.y_m + f * (b.pose.y_m - a.pose.y_m);
    p.yaw_rad = a.pose.yaw_rad + f * std::remainder(b.pose.yaw_rad - a.pose.yaw_rad, 2.0 * M_PI);
    return p;
  }

 private:
  std::vector<Stamped> poses_;
  mutable std::size_t cursor_ = 0;
};

// The mount of `frame` on base_link from tf_first_seen.txt ("parent child tx ty tz qx qy qz qw").
bool load_mount(const std::string& path, const std::string& frame, pc::Pose2& mount) {
  std::FILE* in = std::fopen(path.c_str(), "r");
  if (in == nullptr) return false;
  char line[512], parent[64], child[64];
  bool found = false;
  while (!found && std::fgets(line, sizeof line, in)) {
    double tx, ty, tz, qx, qy, qz, qw;
    if (std::sscanf(line, "%63s %63s %lf %lf %lf %lf %lf %lf %lf", parent, child, &tx, &ty, &tz,
                    &qx, &qy, &qz, &qw) == 9 &&
        (std::strcmp(parent, "base_link") == 0 || std::strcmp(parent, "/base_link") == 0) &&
        frame == child) {
      mount = {tx, ty, std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))};
      found = true;
    }
  }
  std::fclose(in);
  return found;
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("laser_eval", "Scores the laser people tracker on recorded, annotated scans (CLEAR MOT).",
          kOptions);
  if (!cli.parse(argc, argv)) return cli.help_shown() ? 0 : 2;
  const char* scans_path = cli.text("scans", nullptr);
  const char* truth_path = cli.text("truth", nullptr);
  if (scans_path == nullptr || truth_path == nullptr) {
    std::fprintf(stderr,
                 "laser_eval: --scans FILE and --truth FILE are required (the data: "
                 "../shared/data/laser_people/general_tracking_moving_1/)\n");
    return 2;
  }
  const double threshold = std::strtod(cli.text("threshold", "0.75"), nullptr);
  if (!(threshold > 0.0)) {
    std::fprintf(stderr, "laser_eval: --threshold must be a positive distance\n");
    return 2;
  }

  // Ground truth, grouped by time.
  std::vector<TruthRow> truth;
  {
    std::FILE* in = std::fopen(truth_path, "r");
    if (in == nullptr) {
      std::fprintf(stderr, "laser_eval: %s: cannot open\n", truth_path);
      return 2;
    }
    char line[256];
    while (std::fgets(line, sizeof line, in)) {
      TruthRow r;
      if (std::sscanf(line, "%lf,%u,%lf,%lf", &r.t, &r.id, &r.x, &r.y) == 4) truth.push_back(r);
    }
    std::fclose(in);
    if (truth.empty()) {
      std::fprintf(stderr, "laser_eval: %s: no rows of bag_time,person_id,x,y\n", truth_path);
      return 2;
    }
  }

  socnav::app::ScanFile scans;
  if (!scans.open(scans_path)) {
    std::fprintf(stderr, "laser_eval: %s: cannot open\n", scans_path);
    return 2;
  }
  // The frame of the scans, for the mount, from the file's comment ("frame_id=left_laser").
  std::string frame;
  Trajectory odometry;
  pc::Pose2 mount;
  const char* odom_option = cli.text("odom", nullptr);
  const std::string odom_path = odom_option ? odom_option : sibling(scans_path, "odom.csv");
  bool use_odometry = !(odom_option && std::strcmp(odom_option, "none") == 0);

  auto scan = std::make_unique<hal::LidarScan>();
  pc::TrackerConfig tracking = fw::tracker_config(fw::Config{});  // the loop's
  std::uint64_t free_births = tracking.birth_min_free_beams;
  if (!cli.number("free-births", free_births, 0, 255, free_births)) return 2;
  tracking.birth_min_free_beams = static_cast<std::uint32_t>(free_births);
  pc::LegDetectorConfig legs;
  if (!cli.real("confirm-travel", tracking.confirm_travel_m, 0.0, 10.0,
                tracking.confirm_travel_m) ||
      !cli.real("tentative-s", tracking.tentative_delete_after_s, 0.0, 10.0,
                tracking.tentative_delete_after_s)) {
    return 2;
  }
  double leg_probability = legs.leg_probability_min;
  if (!cli.real("leg-probability", leg_probability, 0.0, 1.0, leg_probability)) return 2;
  legs.leg_probability_min = static_cast<float>(leg_probability);
  auto people = std::make_unique<pc::LaserPeople>(legs, tracking);
  double sector_min_deg = -135.0, sector_max_deg = 135.0;
  if (!cli.real("min-angle", sector_min_deg, -180.0, 180.0, sector_min_deg) ||
      !cli.real("max-angle", sector_max_deg, -180.0, 180.0, sector_max_deg)) {
    return 2;
  }
  const bool only_seen = !cli.has("occluded");
  pc::ClearMot mot(threshold);
  std::size_t next_truth = 0;
  std::uint64_t scan_count = 0, malformed = 0, candidates = 0;
  double previous_t = -1.0, last_scan_t = 0.0;
  hal::MonotonicClock clock;
  hal::TimeNs busy_ns = 0;
  pc::Pose2 laser_at_last_scan;

  // The benchmark's protocol (Leigh et al.'s clear_mot.py): every scan is a frame, scored with the
  // tracks as they stand after it against the people annotated before the next scan (a scan
  // where nobody was annotated counts its tracks as false positives); people and tracks outside
  // the annotated sector of the sensor's view are left out on both sides. Only the scans of the
  // annotated span, from the one the first annotation follows to the one the last follows, are
  // frames: the recording goes on unannotated before and after it.
  const double span_last = truth.back().t;
  bool span_started = false;
  const auto in_sector = [&](double x, double y) {
    const double angle = std::atan2(y, x) * 180.0 / M_PI;
    return angle >= sector_min_deg && angle <= sector_max_deg;
  };
  const auto score_frame = [&](double at, std::vector<pc::MotObject>& gt) {
    std::vector<pc::MotObject> hyp;
    const pc::Pose2 laser = use_odometry ? odometry.at(at) * mount : pc::Pose2{};
    for (const pc::Track& track : people->tracker().tracks()) {
      if (!track.confirmed || (only_seen && !track.updated)) continue;
      const double dt = at - last_scan_t;  // carry the track to the annotated instant
      double lx = 0.0, ly = 0.0;
      laser.to_local(track.state(0) + track.state(2) * dt, track.state(1) + track.state(3) * dt, lx,
                     ly);
      if (in_sector(lx, ly)) hyp.push_back({track.id, lx, ly});
    }
    std::erase_if(gt, [&](const pc::MotObject& o) { return !in_sector(o.x_m, o.y_m); });
    mot.frame(gt, hyp);
  };
  // Scores the frame of the last scan: the annotated instants before `until`.
  const auto score_until = [&](double until) {
    bool scored = false;
    while (next_truth < truth.size() && truth[next_truth].t < until) {
      const double at = truth[next_truth].t;
      std::vector<pc::MotObject> gt;
      for (; next_truth < truth.size() && truth[next_truth].t == at; ++next_truth) {
        gt.push_back({truth[next_truth].id, truth[next_truth].x, truth[next_truth].y});
      }
      if (previous_t < 0.0) continue;  // before the first scan: nothing to compare
      score_frame(at, gt);
      scored = span_started = true;
    }
    if (!scored && span_started && previous_t <= span_last) {
      std::vector<pc::MotObject> nobody;
      score_frame(last_scan_t, nobody);
    }
  };

  double t = 0.0;
  while (scans.next(*scan, t)) {
    if (scan_count == 0 && use_odometry && odometry.empty()) {
      frame = scans.frame();
      std::string error;
      if (!odometry.load(odom_path, error)) {
        if (odom_option) {
          std::fprintf(stderr, "laser_eval: %s\n", error.c_str());
          return 2;
        }
        use_odometry = false;  // no odometry beside the scans: track in the sensor's frame
      } else if (!load_mount(sibling(scans_path, "tf_first_seen.txt"), frame, mount)) {
        std::fprintf(stderr,
                     "laser_eval: no base_link -> %s mount in tf_first_seen.txt beside "
                     "the scans; tracking in the sensor's frame\n",
                     frame.c_str());
        use_odometry = false;
      }
    }
    if (!(t > previous_t)) {
      ++malformed;
      continue;
    }
    scan->stamp_ns = static_cast<hal::TimeNs>((t - truth.front().t + 1000.0) * 1e9);
    score_until(t);
    const pc::Pose2 laser = use_odometry ? odometry.at(t) * mount : pc::Pose2{};
    const hal::TimeNs start = clock.now_ns();
    people->step(*scan, laser);
    busy_ns += clock.now_ns() - start;
    candidates += people->legs().people.size();
    laser_at_last_scan = laser;
    previous_t = last_scan_t = t;
    ++scan_count;
  }
  malformed += scans.malformed();
  // A damaged file (a line cut short, a scan out of order) cannot be scored: the annotations
  // after the damage would be matched against tracks that saw no scan there.
  if (malformed > 0) {
    std::fprintf(stderr,
                 "laser_eval: %s: %llu malformed or out-of-order scans of %llu: a damaged or cut "
                 "file; not scoring it\n",
                 scans_path, static_cast<unsigned long long>(malformed),
                 static_cast<unsigned long long>(scan_count + malformed));
    return 1;
  }
  // Annotations long after the last scan are of a recording the file no longer holds.
  constexpr double kScanGapS = 0.5;
  if (scan_count == 0 || span_last > last_scan_t + kScanGapS) {
    std::fprintf(stderr,
                 "laser_eval: %s: the annotations run to t = %.3f s but the scans end at %.3f s: "
                 "not scoring the rest against stale tracks\n",
                 scans_path, span_last, last_scan_t);
    return 1;
  }
  score_until(1e300);

  const pc::MotCounts& c = mot.counts();
  std::printf(
      "laser_eval: %llu scans (%llu malformed), %llu frames (the scans of the annotated span), "
      "%llu people-instants, "
      "tracking in the %s frame\n",
      static_cast<unsigned long long>(scan_count), static_cast<unsigned long long>(malformed),
      static_cast<unsigned long long>(c.frames), static_cast<unsigned long long>(c.ground_truth),
      use_odometry ? "odometry" : "sensor's");
  std::printf(
      "MOTA %.1f %%  MOTP %.3f m  recall %.1f %%  misses %llu  false positives %llu  id switches "
      "%llu  "
      "(threshold %.2f m)\n",
      100.0 * c.mota(), c.motp_m(), 100.0 * c.recall(), static_cast<unsigned long long>(c.misses),
      static_cast<unsigned long long>(c.false_positives),
      static_cast<unsigned long long>(c.id_switches), threshold);
  std::printf("leg candidates per scan %.2f; legs + tracker %.1f us per scan\n",
              scan_count ? static_cast<double>(candidates) / scan_count : 0.0,
              scan_count ? hal::ns_to_us(busy_ns) / scan_count : 0.0);
  if (const char* path = cli.text("json", nullptr)) {
    std::FILE* out = std::fopen(path, "w");
    if (out == nullptr) {
      std::fprintf(stderr, "laser_eval: %s: cannot write\n", path);
      return 1;
    }
    fw::JsonWriter json(out);
    json.begin_object();
    json.value("scans", scan_count);
    json.value("frames", c.frames);
    json.value("ground_truth", c.ground_truth);
    json.value("mota", c.mota());
    json.value("motp_m", c.motp_m());
    json.value("recall", c.recall());
    json.value("matches", c.matches);
    json.value("misses", c.misses);
    json.value("false_positives", c.false_positives);
    json.value("id_switches", c.id_switches);
    json.value("threshold_m", threshold);
    json.value("odometry_frame", use_odometry);
    json.value("min_angle_deg", sector_min_deg);
    json.value("max_angle_deg", sector_max_deg);
    json.value("occluded_scored", !only_seen);
    json.value("free_births", free_births);
    json.value("confirm_travel_m", tracking.confirm_travel_m);
    json.value("tentative_s", tracking.tentative_delete_after_s);
    json.value("leg_probability", leg_probability);
    json.value("us_per_scan", scan_count ? hal::ns_to_us(busy_ns) / scan_count : 0.0);
    json.end_object();
    json.finish();
    std::fclose(out);
  }
  return 0;
}
