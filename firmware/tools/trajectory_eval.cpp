// trajectory_eval: the laser path (simulated UST-20LX scans of people walking real recorded
// trajectories, with clutter) scored with CLEAR MOT against where the people were, at 0 %, 5 % and
// 20 % clutter. Trajectories in the ETH/UCY layout "frame person x y"
// (../shared/data/trajectories/).
#include "socnav/sim/trajectory_eval.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "cli.hpp"
#include "socnav/firmware/json_writer.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace fw = socnav::firmware;

constexpr CliOption kOptions[] = {
    {"trajectories", "FILE",
     "frame person x y rows (e.g. ../shared/data/trajectories/crowds_zara01.txt)"},
    {"frame-period", "S", "seconds per frame (default 0.04: 10 frames = 0.4 s; obsmat: 0.0667)"},
    {"obsmat", nullptr, "rows are BIWI/EWAP obsmat.txt: frame person x z y vx vz vy"},
    {"duration", "S", "seconds of the file to replay (default: all of it)"},
    {"seed", "N", "seed of the sensor noise and the clutter (default 1)"},
    {"free-births", "N",
     "start tracks only where N beams saw through before (default the loop's, "
     "perception.birth_free_beams: 7, Leigh et al.'s test; 0: anywhere)"},
    {"json", "FILE", "write the table to FILE"},
};

}  // namespace

int main(int argc, char** argv) {
  Cli cli("trajectory_eval", "Scores the laser path on recorded pedestrian trajectories.",
          kOptions);
  if (!cli.parse(argc, argv)) return cli.help_shown() ? 0 : 2;
  const char* path = cli.text("trajectories", nullptr);
  if (path == nullptr) {
    std::fprintf(stderr, "trajectory_eval: --trajectories FILE is required\n");
    return 2;
  }
  std::uint64_t seed = 1, free_births = 0;
  const std::uint64_t loop_free_births = fw::TrajectoryEvalOptions{}.birth_min_free_beams;
  const bool obsmat = cli.has("obsmat");
  double period = 0.0, duration = 0.0;
  if (!cli.number("seed", 1, 0, UINT32_MAX, seed) ||
      !cli.number("free-births", loop_free_births, 0, 255, free_births) ||
      !cli.real("frame-period", obsmat ? 0.0666667 : 0.04, 1e-4, 10.0, period) ||
      !cli.real("duration", 0.0, 0.1, 1e6, duration)) {
    return 2;
  }
  auto points = fw::load_trajectories(
      path, period, obsmat ? fw::TrajectoryLayout::kObsmat : fw::TrajectoryLayout::kFramePersonXY);
  if (!points) {
    std::fprintf(stderr, "trajectory_eval: %s\n", points.error().message.c_str());
    return 2;
  }
  // The whole file unless told: past its last row nobody is annotated.
  const double span_s = points.value().back().time_s - points.value().front().time_s;
  const double replayed_s = duration > 0.0 ? std::min(duration, span_s) : span_s;
  std::FILE* json_file = nullptr;
  if (const char* json_path = cli.text("json", nullptr)) {
    json_file = std::fopen(json_path, "w");
    if (json_file == nullptr) {
      std::fprintf(stderr, "trajectory_eval: %s: cannot write\n", json_path);
      return 1;
    }
  }
  fw::JsonWriter json(json_file != nullptr ? json_file : stdout);
  if (json_file != nullptr) {
    json.begin_object();
    json.value("trajectories", path);
    json.value("duration_s", replayed_s);
    json.begin_array("clutter");
  }
  std::printf("%s: %.1f s replayed (the file holds %.1f s)\n", path, replayed_s, span_s);
  std::printf(
      "clutter  people  gt-instants   MOTA    MOTP    recall  misses  false-pos  id-switches  "
      "recall-of-visible\n");
  for (double clutter : {0.0, 0.05, 0.20}) {
    fw::TrajectoryEvalOptions o;
    o.clutter = clutter;
    o.duration_s = duration;
    o.seed = seed;
    o.birth_min_free_beams = static_cast<std::uint32_t>(free_births);
    const fw::TrajectoryEvalResult r = fw::evaluate_laser_path(points.value(), o);
    const auto& c = r.counts;
    std::printf(
        "%5.0f %%  %6u  %11llu  %5.1f %%  %.3f m  %5.1f %%  %6llu  %9llu  %11llu  %5.1f %% of "
        "%llu\n",
        clutter * 100, r.people, static_cast<unsigned long long>(c.ground_truth), 100 * c.mota(),
        c.motp_m(), 100 * c.recall(), static_cast<unsigned long long>(c.misses),
        static_cast<unsigned long long>(c.false_positives),
        static_cast<unsigned long long>(c.id_switches), 100 * r.visible_recall(),
        static_cast<unsigned long long>(r.visible));
    if (json_file != nullptr) {
      json.begin_object();
      json.value("clutter", clutter);
      json.value("mota", c.mota());
      json.value("motp_m", c.motp_m());
      json.value("recall", c.recall());
      json.value("misses", c.misses);
      json.value("false_positives", c.false_positives);
      json.value("id_switches", c.id_switches);
      json.value("ground_truth", c.ground_truth);
      json.value("visible", r.visible);
      json.value("visible_recall", r.visible_recall());
      json.end_object();
    }
  }
  if (json_file != nullptr) {
    json.end_array();
    json.end_object();
    json.finish();
    std::fclose(json_file);
  }
  return 0;
}
