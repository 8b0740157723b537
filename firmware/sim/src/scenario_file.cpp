// Scenario file reading (yaml-cpp). yaml-cpp reports errors by throwing, so this translation unit
// is built with exceptions and catches them all at its boundary; it runs at start-up only.
#include "socnav/sim/scenario_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>

namespace socnav::firmware {
namespace {

using hal::Error;
using hal::ErrorCode;
using hal::sim::Point2;
using hal::sim::ScenarioTemplate;

constexpr std::string_view kTopKeys[] = {"name",  "map",          "start",        "start_yaw_deg",
                                         "goal",  "time_limit_s", "people_count", "people",
                                         "crowd", "faults"};
constexpr std::string_view kFaultKeys[] = {"kind", "at_s", "for_s", "stolen_ms"};
constexpr std::string_view kCrowdKeys[] = {"file",   "format",  "frame_period_s",
                                           "offset", "start_s", "awareness"};
constexpr std::string_view kMapKeys[] = {"rows", "resolution_m", "origin", "file"};
constexpr std::string_view kPersonKeys[] = {"start",     "behaviour",      "waypoints", "loop",
                                            "speed_mps", "looks_at_robot", "awareness"};

template <typename T>
struct Named {
  std::string_view name;
  T value;
};
constexpr Named<hal::sim::WalkMode> kBehaviours[] = {
    {"stand", hal::sim::WalkMode::kStand},
    {"waypoints", hal::sim::WalkMode::kWaypoints},
    {"random", hal::sim::WalkMode::kRandom},
    {"social_force", hal::sim::WalkMode::kSocialForce}};
constexpr Named<hal::sim::CrowdFormat> kCrowdFormats[] = {
    {"frame_person_xy", hal::sim::CrowdFormat::kFramePersonXY},
    {"obsmat", hal::sim::CrowdFormat::kObsmat},
    {"ucy_vsp", hal::sim::CrowdFormat::kUcyVsp}};
constexpr Named<hal::sim::FaultKind> kFaultKinds[] = {
    {"lidar_dropout", hal::sim::FaultKind::kLidarDropout},
    {"camera_freeze", hal::sim::FaultKind::kCameraFreeze},
    {"cpu_hog", hal::sim::FaultKind::kCpuHog},
    {"base_drive_fault", hal::sim::FaultKind::kBaseDriveFault},
    {"base_heartbeat_loss", hal::sim::FaultKind::kBaseHeartbeatLoss},
    {"base_bus_off", hal::sim::FaultKind::kBaseBusOff}};
constexpr Named<hal::sim::TrueAwareness> kAwareness[] = {
    {"gaze", hal::sim::TrueAwareness::kFromGaze},
    {"aware", hal::sim::TrueAwareness::kAware},
    {"unaware", hal::sim::TrueAwareness::kUnaware}};

std::string list(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

// Reads one file's nodes into a template, keeping the first problem with its line and key.
class Reader {
 public:
  Reader(const char* origin, const char* folder) : origin_(origin), folder_(folder) {}

  bool failed() const { return failed_; }
  const Error& error() const { return error_; }

  __attribute__((format(printf, 4, 5))) void fail(const YAML::Node& node, const std::string& key,
                                                  const char* fmt, ...) {
    if (failed_) return;  // the first problem is the one to fix first
    char detail[240];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(detail, sizeof detail, fmt, args);
    va_end(args);
    error_ = Error::make(ErrorCode::kInvalidArgument, "%s:%d: %s: %s", origin_,
                         node.Mark().line + 1, key.c_str(), detail);
    failed_ = true;
  }

  // A mapping whose keys are all among `known`.
  bool mapping(const YAML::Node& node, const std::string& key,
               std::span<const std::string_view> known) {
    if (!node.IsMap()) {
      fail(node, key, "expected a mapping with keys: %s", list(known).c_str());
      return false;
    }
    for (const auto& entry : node) {
      const std::string name = entry.first.Scalar();
      bool ok = false;
      for (std::string_view k : known) ok = ok || k == name;
      if (!ok) {
        fail(entry.first, key.empty() ? name : key + "." + name, "unknown key (known: %s)",
             list(known).c_str());
        return false;
      }
    }
    return true;
  }

  bool number(const YAML::Node& node, const std::string& key, double min, double max, double& out) {
    if (!node.IsScalar()) {
      fail(node, key, "expected a number from %g to %g", min, max);
      return false;
    }
    const std::string& s = node.Scalar();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v)) {
      fail(node, key, "'%s' is not a number; expected %g to %g", s.c_str(), min, max);
      return false;
    }
    if (v < min || v > max) {
      fail(node, key, "%s is out of range %g to %g", s.c_str(), min, max);
      return false;
    }
    out = v;
    return true;
  }

  bool whole(const YAML::Node& node, const std::string& key, std::uint32_t min, std::uint32_t max,
             std::uint32_t& out) {
    double v = 0.0;
    if (!number(node, key, min, max, v)) return false;
    if (v != std::floor(v)) {
      fail(node, key, "'%s' is not a whole number", node.Scalar().c_str());
      return false;
    }
    out = static_cast<std::uint32_t>(v);
    return true;
  }

  bool boolean(const YAML::Node& node, const std::string& key, bool& out) {
    if (node.IsScalar() && (node.Scalar() == "true" || node.Scalar() == "false")) {
      out = node.Scalar() == "true";
      return true;
    }
    fail(node, key, "expected true or false");
    return false;
  }

  // A number, or [lo, hi] for a value drawn each run.
  bool range(const YAML::Node& node, const std::string& key, double min, double max,
             hal::sim::DrawnRange& out) {
    if (node.IsSequence()) {
      if (node.size() != 2) {
        fail(node, key, "expected a number or [lo, hi], found a list of %zu", node.size());
        return false;
      }
      if (!number(node[0], key + "[0]", min, max, out.lo) ||
          !number(node[1], key + "[1]", min, max, out.hi)) {
        return false;
      }
      if (out.lo > out.hi) {
        fail(node, key, "[%g, %g]: the low end is above the high end", out.lo, out.hi);
        return false;
      }
      return true;
    }
    if (!number(node, key, min, max, out.lo)) return false;
    out.hi = out.lo;
    return true;
  }

  // [x, y] in metres, or {cell: [i, j]}: that cell's centre on a grid map.
  bool point(const YAML::Node& node, const std::string& key, const ScenarioTemplate& t,
             Point2& out) {
    constexpr double kFar = 1e5;
    if (node.IsMap()) {
      constexpr std::string_view kCellKeys[] = {"cell"};
      if (!mapping(node, key, kCellKeys)) return false;
      if (t.map_rows.empty()) {
        fail(node, key, "a cell needs a map given as rows; give [x, y] in metres");
        return false;
      }
      const YAML::Node cell = node["cell"];
      double i = 0.0, j = 0.0;
      const double w = static_cast<double>(t.map_rows[0].size());
      const double h = static_cast<double>(t.map_rows.size());
      if (!cell.IsSequence() || cell.size() != 2) {
        fail(node, key + ".cell", "expected [column, row] (row 0 at the bottom)");
        return false;
      }
      if (!number(cell[0], key + ".cell[0]", 0, w - 1, i) ||
          !number(cell[1], key + ".cell[1]", 0, h - 1, j)) {
        return false;
      }
      out = {t.map_origin_x_m + (std::floor(i) + 0.5) * t.map_resolution_m,
             t.map_origin_y_m + (std::floor(j) + 0.5) * t.map_resolution_m};
      return true;
    }
    if (!node.IsSequence() || node.size() != 2) {
      fail(node, key, "expected [x, y] in metres or {cell: [column, row]}");
      return false;
    }
    return number(node[0], key + "[0]", -kFar, kFar, out.x_m) &&
           number(node[1], key + "[1]", -kFar, kFar, out.y_m);
  }

  template <typename T, std::size_t N>
  bool pick(const YAML::Node& node, const std::string& key, const Named<T> (&table)[N], T& out) {
    std::string names;
    for (const Named<T>& entry : table) {
      if (node.IsScalar() && entry.name == node.Scalar()) {
        out = entry.value;
        return true;
      }
      names += (names.empty() ? "" : ", ") + std::string(entry.name);
    }
    fail(node, key, "'%s' is not one of: %s", node.IsScalar() ? node.Scalar().c_str() : "?",
         names.c_str());
    return false;
  }

  // A file's path, resolved against the scenario file's folder when relative.
  bool file(const YAML::Node& node, const std::string& key, const char* what,
            hal::FixedString<256>& out) {
    std::string path = node.IsScalar() ? node.Scalar() : "";
    if (path.empty()) {
      fail(node, key, "expected %s", what);
      return false;
    }
    if (path[0] != '/' && folder_ != nullptr && folder_[0] != '\0') {
      path = std::string(folder_) + "/" + path;
    }
    if (!out.assign(path)) {
      fail(node, key, "the path is longer than %zu characters", out.capacity() - 1);
      return false;
    }
    return true;
  }

  bool crowd(const YAML::Node& node, hal::sim::CrowdTemplate& c) {
    if (!mapping(node, "crowd", kCrowdKeys)) return false;
    if (!node["file"].IsDefined()) {
      fail(node, "crowd", "a crowd needs file: the recording");
      return false;
    }
    if (!file(node["file"], "crowd.file", "the path of a trajectory recording", c.file)) {
      return false;
    }
    if (const YAML::Node f = node["format"]; f.IsDefined()) {
      if (!pick(f, "crowd.format", kCrowdFormats, c.format)) return false;
    }
    if (const YAML::Node p = node["frame_period_s"]; p.IsDefined()) {
      if (!number(p, "crowd.frame_period_s", 1e-4, 10.0, c.frame_period_s)) return false;
    }
    if (const YAML::Node o = node["offset"]; o.IsDefined()) {
      if (!point(o, "crowd.offset", ScenarioTemplate{}, c.offset)) return false;
    }
    if (const YAML::Node st = node["start_s"]; st.IsDefined()) {
      if (!range(st, "crowd.start_s", 0.0, 1e6, c.start_s)) return false;
    }
    if (const YAML::Node a = node["awareness"]; a.IsDefined()) {
      if (!pick(a, "crowd.awareness", kAwareness, c.awareness)) return false;
    }
    return true;
  }

  bool faults(const YAML::Node& list, ScenarioTemplate& t) {
    if (!list.IsSequence() || list.size() > hal::sim::Scenario::kMaxFaults) {
      fail(list, "faults", "expected a list of at most %zu faults", hal::sim::Scenario::kMaxFaults);
      return false;
    }
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string key = "faults[" + std::to_string(k) + "]";
      const YAML::Node f = list[k];
      if (!mapping(f, key, kFaultKeys)) return false;
      for (const char* required : {"kind", "at_s", "for_s"}) {
        if (!f[required].IsDefined()) {
          fail(f, key, "a fault needs kind, at_s and for_s");
          return false;
        }
      }
      hal::sim::ScenarioFault fault;
      if (!pick(f["kind"], key + ".kind", kFaultKinds, fault.kind) ||
          !number(f["at_s"], key + ".at_s", 0.0, 86400.0, fault.at_s) ||
          !number(f["for_s"], key + ".for_s", 0.01, 86400.0, fault.for_s)) {
        return false;
      }
      const bool hog = fault.kind == hal::sim::FaultKind::kCpuHog;
      if (hog != f["stolen_ms"].IsDefined()) {
        fail(f, key,
             hog ? "a cpu_hog needs stolen_ms: the time taken at each clock reading"
                 : "stolen_ms goes with kind cpu_hog");
        return false;
      }
      if (hog && !number(f["stolen_ms"], key + ".stolen_ms", 0.01, 1000.0, fault.stolen_ms)) {
        return false;
      }
      (void)t.faults.try_push_back(fault);
    }
    return true;
  }

  bool map(const YAML::Node& node, ScenarioTemplate& t) {
    if (!mapping(node, "map", kMapKeys)) return false;
    const bool rows = node["rows"].IsDefined(), named = node["file"].IsDefined();
    if (rows == named) {
      fail(node, "map",
           "give either rows (a grid drawn in '#' and '.') or file (a map_server "
           "YAML file)");
      return false;
    }
    if (named) {
      if (node["resolution_m"].IsDefined() || node["origin"].IsDefined()) {
        fail(node, "map", "a map file has its own resolution and origin");
        return false;
      }
      return file(node["file"], "map.file", "the path of a map_server YAML file", t.map_file);
    }
    const YAML::Node r = node["rows"];
    if (!r.IsSequence() || r.size() == 0 || r.size() > hal::sim::Scenario::kMaxMapRows) {
      fail(r, "map.rows", "expected a list of 1 to %zu rows of '#' and '.'",
           hal::sim::Scenario::kMaxMapRows);
      return false;
    }
    for (std::size_t k = 0; k < r.size(); ++k) {
      const std::string key = "map.rows[" + std::to_string(k) + "]";
      const std::string row = r[k].IsScalar() ? r[k].Scalar() : "";
      if (row.empty() || row.size() > ScenarioTemplate::kMaxRowCells ||
          row.find_first_not_of("#.") != std::string::npos) {
        fail(r[k], key, "expected 1 to %zu cells of '#' (wall) and '.' (free)",
             ScenarioTemplate::kMaxRowCells);
        return false;
      }
      if (k > 0 && row.size() != t.map_rows[0].size()) {
        fail(r[k], key, "%zu cells, the first row has %zu", row.size(), t.map_rows[0].size());
        return false;
      }
      (void)t.map_rows.try_push_back(ScenarioTemplate::Row(row));
    }
    if (const YAML::Node res = node["resolution_m"]; res.IsDefined()) {
      if (!number(res, "map.resolution_m", 0.01, 10.0, t.map_resolution_m)) return false;
    }
    if (const YAML::Node origin = node["origin"]; origin.IsDefined()) {
      Point2 o;
      if (!point(origin, "map.origin", ScenarioTemplate{}, o)) return false;
      t.map_origin_x_m = o.x_m;
      t.map_origin_y_m = o.y_m;
    }
    return true;
  }

  bool person(const YAML::Node& node, const std::string& key, ScenarioTemplate& t,
              hal::sim::PersonTemplate& p) {
    if (!mapping(node, key, kPersonKeys)) return false;
    if (!node["start"].IsDefined()) {
      fail(node, key, "a person needs a start");
      return false;
    }
    if (!point(node["start"], key + ".start", t, p.start)) return false;
    if (const YAML::Node b = node["behaviour"]; b.IsDefined()) {
      if (!pick(b, key + ".behaviour", kBehaviours, p.mode)) return false;
    }
    const YAML::Node w = node["waypoints"];
    const bool walks =
        p.mode == hal::sim::WalkMode::kWaypoints || p.mode == hal::sim::WalkMode::kSocialForce;
    if (walks != w.IsDefined()) {
      fail(node, key,
           walks ? "this behaviour walks waypoints: give waypoints: [[x, y], ...]"
                 : "waypoints go with behaviour waypoints or social_force");
      return false;
    }
    if (walks) {
      if (!w.IsSequence() || w.size() == 0 || w.size() > hal::sim::PersonSpec::kMaxWaypoints) {
        fail(w, key + ".waypoints", "expected a list of 1 to %zu points",
             hal::sim::PersonSpec::kMaxWaypoints);
        return false;
      }
      for (std::size_t k = 0; k < w.size(); ++k) {
        Point2 q;
        if (!point(w[k], key + ".waypoints[" + std::to_string(k) + "]", t, q)) return false;
        (void)p.waypoints.try_push_back(q);
      }
    }
    if (const YAML::Node l = node["loop"]; l.IsDefined()) {
      if (!boolean(l, key + ".loop", p.loop_waypoints)) return false;
    }
    if (const YAML::Node v = node["speed_mps"]; v.IsDefined()) {
      if (!range(v, key + ".speed_mps", 0.0, 3.0, p.speed_mps)) return false;
    }
    if (const YAML::Node g = node["looks_at_robot"]; g.IsDefined()) {
      bool looks = false;
      if (g.IsScalar() && (g.Scalar() == "true" || g.Scalar() == "false")) {
        (void)boolean(g, key + ".looks_at_robot", looks);
        p.look_probability = looks ? 1.0 : 0.0;
      } else if (!number(g, key + ".looks_at_robot", 0.0, 1.0, p.look_probability)) {
        return false;
      }
    }
    if (const YAML::Node a = node["awareness"]; a.IsDefined()) {
      if (!pick(a, key + ".awareness", kAwareness, p.awareness)) return false;
    }
    return true;
  }

  bool people(const YAML::Node& root, ScenarioTemplate& t) {
    const YAML::Node list = root["people"];
    if (list.IsDefined()) {
      if (!list.IsSequence() || list.size() > hal::sim::Scenario::kMaxPeople) {
        fail(list, "people", "expected a list of at most %zu people",
             hal::sim::Scenario::kMaxPeople);
        return false;
      }
      for (std::size_t k = 0; k < list.size(); ++k) {
        hal::sim::PersonTemplate p;
        if (!person(list[k], "people[" + std::to_string(k) + "]", t, p)) return false;
        (void)t.people.try_push_back(p);
      }
    }
    const auto listed = static_cast<std::uint32_t>(t.people.size());
    t.people_min = t.people_max = listed;
    const YAML::Node count = root["people_count"];
    if (!count.IsDefined()) return true;
    if (count.IsSequence()) {
      if (count.size() != 2 || !whole(count[0], "people_count[0]", 0, listed, t.people_min) ||
          !whole(count[1], "people_count[1]", 0, listed, t.people_max)) {
        if (!failed_) fail(count, "people_count", "expected N or [min, max]");
        return false;
      }
      if (t.people_min > t.people_max) {
        fail(count, "people_count", "the minimum is above the maximum");
        return false;
      }
      return true;
    }
    if (!whole(count, "people_count", 0, listed, t.people_min)) return false;
    t.people_max = t.people_min;
    return true;
  }

  bool scenario(const YAML::Node& root, ScenarioTemplate& t) {
    if (!mapping(root, "", kTopKeys)) return false;
    if (const YAML::Node n = root["name"]; n.IsDefined()) {
      if (!n.IsScalar() || !t.name.assign(n.Scalar())) {
        fail(n, "name", "expected a name of at most %zu characters", t.name.capacity() - 1);
        return false;
      }
    }
    for (const char* required : {"map", "start", "goal"}) {
      if (!root[required].IsDefined()) {
        fail(root, required, "missing: a scenario needs map, start and goal");
        return false;
      }
    }
    if (!map(root["map"], t)) return false;
    Point2 start;
    if (!point(root["start"], "start", t, start) || !point(root["goal"], "goal", t, t.goal)) {
      return false;
    }
    double yaw_deg = 0.0;
    if (const YAML::Node y = root["start_yaw_deg"]; y.IsDefined()) {
      if (!number(y, "start_yaw_deg", -360.0, 360.0, yaw_deg)) return false;
    }
    t.robot_start = {start.x_m, start.y_m, yaw_deg * 3.141592653589793 / 180.0};
    if (const YAML::Node c = root["crowd"]; c.IsDefined()) {
      if (!crowd(c, t.crowd)) return false;
    }
    if (const YAML::Node f = root["faults"]; f.IsDefined()) {
      if (!faults(f, t)) return false;
    }
    if (const YAML::Node l = root["time_limit_s"]; l.IsDefined()) {
      double s = 0.0;
      if (!number(l, "time_limit_s", 1.0, 86400.0, s)) return false;
      t.time_limit_ns = static_cast<hal::TimeNs>(s * 1e9);
    }
    return people(root, t);
  }

 private:
  const char* origin_;
  const char* folder_;
  Error error_;
  bool failed_ = false;
};

// The file's name without its folder and extension.
std::string stem(std::string_view path) {
  const std::size_t slash = path.rfind('/');
  std::string_view base = slash == path.npos ? path : path.substr(slash + 1);
  if (base.size() > 5 && base.substr(base.size() - 5) == ".yaml") base.remove_suffix(5);
  return std::string(base);
}

}  // namespace

hal::Result<ScenarioTemplate> load_scenario_text(const char* text, const char* origin,
                                                 const char* folder) {
  try {
    const YAML::Node root = YAML::Load(text);
    ScenarioTemplate t;
    (void)t.name.assign(stem(origin));
    Reader reader(origin, folder);
    if (!reader.scenario(root, t)) {
      if (reader.failed()) return reader.error();
      return Error::make(ErrorCode::kParseError, "%s: not a scenario", origin);
    }
    return t;
  } catch (const YAML::Exception& e) {
    return Error::make(ErrorCode::kParseError, "%s:%d:%d: %s", origin, e.mark.line + 1,
                       e.mark.column + 1, e.msg.c_str());
  } catch (const std::exception& e) {
    return Error::make(ErrorCode::kParseError, "%s: %s", origin, e.what());
  }
}

hal::Result<ScenarioTemplate> load_scenario_file(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return Error::make(ErrorCode::kNotFound, "%s: cannot open the scenario file: %s", path,
                       std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  const std::string_view p(path);
  const std::size_t slash = p.rfind('/');
  const std::string folder(slash == p.npos ? std::string_view(".") : p.substr(0, slash));
  return load_scenario_text(text.str().c_str(), path, folder.c_str());
}

const char* scenario_folder() {
  return SOCNAV_SCENARIO_DIR;
}

hal::Result<ScenarioTemplate> find_scenario(const char* name_or_path) {
  const std::string_view text(name_or_path);
  const bool is_path =
      text.find('/') != text.npos || (text.size() > 5 && text.substr(text.size() - 5) == ".yaml");
  if (is_path) return load_scenario_file(name_or_path);
  if (text.empty() ||
      text.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != text.npos) {
    return Error::make(ErrorCode::kInvalidArgument,
                       "scenario '%s': expected a name (letters, digits, _ and -) or a .yaml file",
                       name_or_path);
  }
  const std::string path = std::string(scenario_folder()) + "/" + std::string(text) + ".yaml";
  std::ifstream probe(path);
  if (!probe) {
    return Error::make(ErrorCode::kNotFound,
                       "unknown scenario '%s': no %s (the shipped scenarios are the .yaml files "
                       "in %s)",
                       name_or_path, path.c_str(), scenario_folder());
  }
  return load_scenario_file(path.c_str());
}

}  // namespace socnav::firmware
