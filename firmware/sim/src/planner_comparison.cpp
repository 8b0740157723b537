#include "socnav/sim/planner_comparison.hpp"

#include <algorithm>
#include <cmath>

#include "socnav/sim/figure_text.hpp"

namespace socnav::firmware {
namespace {

struct PairedFigure {
  std::string_view key;  // in the JSON's "paired"
  const char* label;     // in the table
  RunFigure figure;
};
constexpr PairedFigure kPaired[] = {
    {"contacts", "contacts", run_contacts},
    {"steps", "steps", run_steps},
    {"steps_with_aware", "steps (someone aware)", run_steps_with_aware},
    {"closest_unaware_m", "closest unaware m", run_closest_unaware},
    {"min_person_distance_m", "closest m", run_min_distance},
    {"wait_time_s", "standing s", run_wait_time},
};

double nan() {
  return NavigationSummary::kNone;
}

}  // namespace

Config planner_config(const Config& base, std::string_view planner) {
  Config c = base;
  if (planner == "path_only") {
    c.planner.social = false;
    c.controller.protective_field = true;
  } else if (planner == "awareness_ignored") {
    c.planner.awareness = PlannedAwareness::kIgnored;
  } else if (planner == "all_aware") {
    c.planner.awareness = PlannedAwareness::kAllAware;
  } else if (planner == "continuous") {
    c.planner.social_model = SocialModelKind::kContinuous;
  } else if (planner == "no_walker_guard") {
    c.planner.walker_guard = false;
  }
  return c;
}

double run_contacts(const SimRunResult& r) {
  return static_cast<double>(r.metrics.collisions_robot + r.metrics.collisions_walker);
}
double run_steps(const SimRunResult& r) {
  return r.metrics.reached_goal ? r.metrics.steps_to_goal : nan();
}
double run_steps_with_aware(const SimRunResult& r) {
  return r.metrics.people_aware > 0 ? run_steps(r) : nan();
}
double run_closest_unaware(const SimRunResult& r) {
  return r.metrics.closest_unaware_mean_m();
}
double run_min_distance(const SimRunResult& r) {
  return r.metrics.min_person_distance_m;
}
double run_wait_time(const SimRunResult& r) {
  return r.metrics.wait_time_s;
}

PairedDifference paired_difference(std::span<const SimRunResult> a, std::span<const SimRunResult> b,
                                   RunFigure figure) {
  PairedDifference d;
  double sum = 0.0, sum_sq = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const double fa = figure(a[k]), fb = figure(b[k]);
    if (std::isnan(fa) || std::isnan(fb)) continue;
    ++d.pairs;
    sum += fb - fa;
    sum_sq += (fb - fa) * (fb - fa);
  }
  if (d.pairs == 0) return d;
  const double n = static_cast<double>(d.pairs);
  d.mean = sum / n;
  d.standard_error = d.pairs > 1
                         ? std::sqrt(std::max(0.0, (sum_sq - n * d.mean * d.mean) / (n - 1.0)) / n)
                         : nan();
  return d;
}

void print_comparison(std::span<const ComparedPlanner> planners, std::FILE* out) {
  std::fprintf(out, "\ncomparison over the same %zu seeds (paired: the planner less %.*s):\n",
               planners.empty() ? std::size_t{0} : planners[0].runs.size(),
               planners.empty() ? 0 : static_cast<int>(planners[0].name.size()),
               planners.empty() ? "" : planners[0].name.data());
  std::fprintf(out, "%-18s %7s %14s %14s %7s %8s %8s %8s %8s %9s\n", "planner", "reached",
               "contacts(r/w)", "steps", "wait_a", "wait_na", "closest", "unaware", "standing",
               "intimate");
  for (const ComparedPlanner& p : planners) {
    const NavigationSummary& s = p.summary;
    char contacts[32], steps[80];
    std::snprintf(contacts, sizeof contacts, "%llu (%llu/%llu)",
                  static_cast<unsigned long long>(s.collisions),
                  static_cast<unsigned long long>(s.collisions_driven),
                  static_cast<unsigned long long>(s.collisions_walker));
    std::snprintf(steps, sizeof steps, "%s +/- %s", FigureText("%.2f", s.steps_mean).text,
                  FigureText("%.2f", s.steps_std).text);
    std::fprintf(out, "%-18.*s %3llu/%-3llu %14s %14s %7s %8s %8s %8s %8s %9s\n",
                 static_cast<int>(p.name.size()), p.name.data(),
                 static_cast<unsigned long long>(s.reached_goal),
                 static_cast<unsigned long long>(s.runs), contacts, steps,
                 FigureText("%.2f", s.wait_distance_aware_mean_m).text,
                 FigureText("%.2f", s.wait_distance_non_aware_mean_m).text,
                 FigureText("%.2f", s.min_person_distance_mean_m).text,
                 FigureText("%.2f", s.closest_unaware_approach_mean_m).text,
                 FigureText("%.1f", s.wait_time_mean_s).text,
                 FigureText("%.2f%%", 100.0 * s.proxemic_share[0]).text);
  }
  if (planners.size() < 2) return;
  std::fprintf(out, "\npaired differences from %.*s, mean +/- standard error (pairs):\n",
               static_cast<int>(planners[0].name.size()), planners[0].name.data());
  std::fprintf(out, "%-18s", "planner");
  for (const PairedFigure& f : kPaired) std::fprintf(out, " %22s", f.label);
  std::fprintf(out, "\n");
  for (std::size_t i = 1; i < planners.size(); ++i) {
    std::fprintf(out, "%-18.*s", static_cast<int>(planners[i].name.size()),
                 planners[i].name.data());
    for (const PairedFigure& f : kPaired) {
      const PairedDifference d = paired_difference(planners[0].runs, planners[i].runs, f.figure);
      char cell[96];
      std::snprintf(cell, sizeof cell, "%s +/- %s (%llu)", FigureText("%+.2f", d.mean).text,
                    FigureText("%.2f", d.standard_error).text,
                    static_cast<unsigned long long>(d.pairs));
      std::fprintf(out, " %22s", cell);
    }
    std::fprintf(out, "\n");
  }
}

void ComparisonSection::write(JsonWriter& json) const {
  if (planners_.empty()) return;
  write_navigation_json(planners_[0].summary, json);
  json.begin_array("comparison");
  for (const ComparedPlanner& p : planners_) {
    json.begin_object();
    json.value("planner", p.name);
    write_navigation_json(p.summary, json);
    json.begin_object("paired");  // this planner less the first, over the same seeds
    for (const PairedFigure& f : kPaired) {
      const PairedDifference d = paired_difference(planners_[0].runs, p.runs, f.figure);
      json.begin_object(f.key);
      json.value("pairs", d.pairs);
      json.value("mean", d.mean);
      json.value("standard_error", d.standard_error);
      json.end_object();
    }
    json.end_object();
    json.end_object();
  }
  json.end_array();
}

}  // namespace socnav::firmware
