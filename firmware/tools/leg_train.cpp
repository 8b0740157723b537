// leg_train: fits the leg classifier (AdaBoost over decision stumps on segment features) to the leg
// training data of Leigh et al. (../shared/data/leg_training/): segments at labelled leg clusters
// are positives, every candidate segment of the people-free scans a negative. Scans 6 and 7 and the
// rear negative scans are held out and scored. Every segment is also learnt thinned to every
// 2nd .. Nth point (--thinning), as it would look from farther. --out writes the model as the C++
// source perception/src/leg_classifier_model.cpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "scan_file.hpp"
#include "socnav/perception/leg_detector.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace hal = socnav::hal;
namespace pc = socnav::perception;

constexpr CliOption kOptions[] = {
    {"data", "DIR", "the leg training data (default ../shared/data/leg_training)"},
    {"out", "FILE", "write the model as C++ source to FILE"},
    {"rounds", "N", "boosting rounds (default 60)"},
    {"thinning", "N",
     "also learn each segment with every 2nd .. Nth point, as from farther (default 3; 1: not)"},
};

struct Sample {
  pc::SegmentFeatures features;
  bool leg = false;
};

struct Leg {
  long scan = 0;
  double x = 0.0, y = 0.0;
};

// The segments the detector would judge: leg-sized, near enough, standing out on both sides.
bool candidate(const pc::ScanSegment& s, const pc::LegDetectorConfig& c) {
  return s.last - s.first + 1u >= c.min_beams && s.width_m >= c.leg_width_min_m &&
         s.width_m <= c.together_width_max_m && s.range_m <= c.max_range_m;
}

bool read_samples(const std::string& scans_path, const std::string& legs_path,
                  std::uint32_t thinning, std::vector<Sample>& out) {
  std::vector<Leg> legs;
  if (!legs_path.empty()) {
    std::FILE* in = std::fopen(legs_path.c_str(), "r");
    if (in == nullptr) return false;
    char line[256], frame[64];
    Leg leg;
    double stamp = 0.0;
    while (std::fgets(line, sizeof line, in)) {
      if (std::sscanf(line, "%ld,%lf,%63[^,],%lf,%lf", &leg.scan, &stamp, frame, &leg.x, &leg.y) ==
          5)
        legs.push_back(leg);
    }
    std::fclose(in);
  }
  socnav::app::ScanFile scans;
  if (!scans.open(scans_path.c_str())) return false;
  pc::LegDetectorConfig config;
  config.classifier = nullptr;  // the geometry only: this is what the classifier learns from
  pc::LegDetector detector(config);
  auto scan = std::make_unique<hal::LidarScan>();
  double index = 0.0;
  while (scans.next(*scan, index)) {
    detector.split(*scan);
    for (const pc::ScanSegment& s : detector.segments()) {
      if (!candidate(s, config)) continue;
      bool at_leg = false;
      for (const Leg& l : legs) {
        if (l.scan == static_cast<long>(index) && std::hypot(l.x - s.x_m, l.y - s.y_m) < 0.15)
          at_leg = true;
      }
      // In a positive scan only the labelled clusters are known: other segments are left out.
      if (!legs_path.empty() && !at_leg) continue;
      out.push_back({s.features, at_leg});
      // Every labelled leg lies within 3 m, where the robot must also see people at 5-8 m: the
      // same segment seen from `step` times as far has about every step-th of its points.
      // Each segment also enters thinned so, its outline and range steps unchanged.
      for (std::uint32_t step = 2; step <= thinning; ++step) {
        const std::uint32_t count = s.last - s.first + 1u;
        if (count / step < config.min_beams) break;
        float x[hal::LidarScan::kMaxBeams], y[hal::LidarScan::kMaxBeams];
        std::uint32_t n = 0;
        for (std::uint32_t b = s.first; b <= s.last; b += step, ++n) {
          x[n] = detector.points_x()[b];
          y[n] = detector.points_y()[b];
        }
        out.push_back(
            {pc::segment_features(x, y, n, s.features.values[pc::SegmentFeatures::kJumpBefore],
                                  s.features.values[pc::SegmentFeatures::kJumpAfter]),
             at_leg});
      }
    }
  }
  return true;
}

struct Score {
  double precision = 0.0, recall = 0.0, accuracy = 0.0;
  std::size_t positives = 0, negatives = 0;
};

Score score(const pc::LegClassifierModel& m, const std::vector<Sample>& samples,
            float threshold = 0.5f) {
  std::size_t tp = 0, fp = 0, fn = 0, correct = 0;
  Score s;
  for (const Sample& x : samples) {
    const bool said = m.probability(x.features) >= threshold;
    tp += said && x.leg;
    fp += said && !x.leg;
    fn += !said && x.leg;
    correct += said == x.leg;
    (x.leg ? s.positives : s.negatives)++;
  }
  s.precision = tp + fp ? static_cast<double>(tp) / (tp + fp) : 0.0;
  s.recall = tp + fn ? static_cast<double>(tp) / (tp + fn) : 0.0;
  s.accuracy = samples.empty() ? 0.0 : static_cast<double>(correct) / samples.size();
  return s;
}

// Discrete AdaBoost (Freund & Schapire) over decision stumps, the two classes starting with equal
// total weight. Each round takes the stump (feature, threshold, side) of least weighted error.
pc::LegClassifierModel fit(const std::vector<Sample>& samples, std::uint32_t rounds) {
  constexpr std::size_t k = pc::SegmentFeatures::kCount;
  const std::size_t n = samples.size();
  std::size_t positives = 0;
  for (const Sample& x : samples) positives += x.leg;
  std::vector<double> weight(n);
  for (std::size_t i = 0; i < n; ++i) {
    weight[i] = samples[i].leg ? 0.5 / positives : 0.5 / (n - positives);
  }
  // Samples in order of each feature, once.
  std::vector<std::vector<std::uint32_t>> order(k, std::vector<std::uint32_t>(n));
  for (std::size_t f = 0; f < k; ++f) {
    for (std::size_t i = 0; i < n; ++i) order[f][i] = static_cast<std::uint32_t>(i);
    std::sort(order[f].begin(), order[f].end(), [&](std::uint32_t a, std::uint32_t b) {
      return samples[a].features.values[f] < samples[b].features.values[f];
    });
  }
  pc::LegClassifierModel m;
  for (std::uint32_t round = 0; round < rounds && round < pc::LegClassifierModel::kMaxStumps;
       ++round) {
    double total_pos = 0.0, total_neg = 0.0;
    for (std::size_t i = 0; i < n; ++i) (samples[i].leg ? total_pos : total_neg) += weight[i];
    double best_error = 1.0;
    pc::Stump best;
    for (std::size_t f = 0; f < k; ++f) {
      // Sweep the threshold up the sorted values: weight of each class at or below it.
      double below_pos = 0.0, below_neg = 0.0;
      for (std::size_t r = 0; r + 1 < n; ++r) {
        const std::uint32_t i = order[f][r];
        (samples[i].leg ? below_pos : below_neg) += weight[i];
        const float here = samples[i].features.values[f];
        const float next = samples[order[f][r + 1]].features.values[f];
        if (next == here) continue;
        // Polarity +1 (above says leg): errors are the legs below and the others above.
        const double error_up = below_pos + (total_neg - below_neg);
        const double error_down = below_neg + (total_pos - below_pos);
        const double error = std::min(error_up, error_down);
        if (error < best_error) {
          best_error = error;
          best.feature = static_cast<std::uint8_t>(f);
          best.threshold = 0.5f * (here + next);
          best.polarity = error_up <= error_down ? 1.0f : -1.0f;
        }
      }
    }
    best_error = std::clamp(best_error, 1e-9, 1.0 - 1e-9);
    if (best_error >= 0.5) break;  // nothing left to learn
    best.alpha = static_cast<float>(0.5 * std::log((1.0 - best_error) / best_error));
    m.stumps[m.count++] = best;
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const float side = samples[i].features.values[best.feature] > best.threshold ? 1.0f : -1.0f;
      const double said = side * best.polarity;
      const double truth = samples[i].leg ? 1.0 : -1.0;
      weight[i] *= std::exp(-best.alpha * said * truth);
      sum += weight[i];
    }
    for (double& w : weight) w /= sum;
  }
  return m;
}

void print_model(std::FILE* out, const pc::LegClassifierModel& m) {
  std::fprintf(out,
               "  static const LegClassifierModel model = [] {\n    LegClassifierModel m;\n    // "
               "feature, threshold, polarity, alpha\n    const Stump stumps[] = {\n");
  for (std::uint32_t i = 0; i < m.count; ++i) {
    const pc::Stump& s = m.stumps[i];
    std::fprintf(out, "        {%u, %.6ef, %.1ff, %.6ef},\n", s.feature, s.threshold, s.polarity,
                 s.alpha);
  }
  std::fprintf(out,
               "    };\n    for (const Stump& s : stumps) m.stumps[m.count++] = s;\n    return "
               "m;\n  }();\n");
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("leg_train", "Fits the leg classifier to the leg training data.", kOptions);
  if (!cli.parse(argc, argv)) return cli.help_shown() ? 0 : 2;
  const std::string dir = std::string(cli.text("data", "../shared/data/leg_training")) + "/";
  std::uint64_t rounds = 0, thinning = 0;
  if (!cli.number("rounds", 60, 1, pc::LegClassifierModel::kMaxStumps, rounds) ||
      !cli.number("thinning", 3, 1, 8, thinning)) {
    return 2;
  }
  const auto thin = static_cast<std::uint32_t>(thinning);
  std::vector<Sample> train, held_out, held_out_thinned;
  const char* train_positive[] = {"positive_1", "positive_2", "positive_3", "positive_4"};
  const char* held_positive[] = {"positive_6", "positive_7"};
  bool ok = true;
  for (const char* p : train_positive) {
    ok &= read_samples(dir + p + "_extracted_scans.txt", dir + p + "_extracted_legs.csv", thin,
                       train);
  }
  for (const char* p : held_positive) {
    ok &= read_samples(dir + p + "_extracted_scans.txt", dir + p + "_extracted_legs.csv", 1,
                       held_out);
    ok &= read_samples(dir + p + "_extracted_scans.txt", dir + p + "_extracted_legs.csv", thin,
                       held_out_thinned);
  }
  ok &= read_samples(dir + "negative_2_left_scan_scans.txt", "", thin, train);
  ok &= read_samples(dir + "negative_2_right_scan_scans.txt", "", thin, train);
  ok &= read_samples(dir + "negative_2_rear_scan_scans.txt", "", 1, held_out);
  ok &= read_samples(dir + "negative_2_rear_scan_scans.txt", "", thin, held_out_thinned);
  if (!ok) {
    std::fprintf(stderr, "leg_train: cannot read the training data in %s\n", dir.c_str());
    return 2;
  }
  const pc::LegClassifierModel model = fit(train, static_cast<std::uint32_t>(rounds));
  const Score t = score(model, train), h = score(model, held_out),
              ht = score(model, held_out_thinned);
  std::printf("train:    %zu legs, %zu other segments: precision %.3f recall %.3f accuracy %.3f\n",
              t.positives, t.negatives, t.precision, t.recall, t.accuracy);
  std::printf("held out: %zu legs, %zu other segments: precision %.3f recall %.3f accuracy %.3f\n",
              h.positives, h.negatives, h.precision, h.recall, h.accuracy);
  std::printf(
      "held out, also thinned: %zu legs, %zu other segments: precision %.3f recall %.3f accuracy "
      "%.3f\n",
      ht.positives, ht.negatives, ht.precision, ht.recall, ht.accuracy);
  for (float threshold : {0.6f, 0.7f, 0.8f, 0.9f}) {
    const Score at = score(model, held_out, threshold);
    std::printf("held out at P(leg) >= %.1f: precision %.3f recall %.3f\n", threshold, at.precision,
                at.recall);
  }
  if (const char* path = cli.text("out", nullptr)) {
    std::FILE* out = std::fopen(path, "w");
    if (out == nullptr) {
      std::fprintf(stderr, "leg_train: %s: cannot write\n", path);
      return 1;
    }
    std::fprintf(
        out,
        "// The leg classifier as fitted by leg_train on Leigh et al.'s leg training data (BSD-3,\n"
        "// ../shared/data/leg_training/): positive_1..4 and the left and right people-free "
        "scans,\n"
        "// each segment also with only every k-th of its points, k = 2 .. %u (as seen from "
        "farther).\n"
        "// Held out (positive_6, positive_7, rear scans): precision %.3f, recall %.3f;\n"
        "// with their thinned copies: precision %.3f, recall %.3f.\n"
        "// Regenerate: build/host-release/firmware/leg_train --out "
        "perception/src/leg_classifier_model.cpp\n"
        "#include \"socnav/perception/leg_classifier.hpp\"\n\n"
        "namespace socnav::perception {\n\n"
        "const LegClassifierModel& trained_leg_classifier() {\n",
        thin, h.precision, h.recall, ht.precision, ht.recall);
    print_model(out, model);
    std::fprintf(out, "  return model;\n}\n\n}  // namespace socnav::perception\n");
    std::fclose(out);
  }
  return 0;
}
