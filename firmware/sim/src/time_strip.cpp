#include "socnav/sim/time_strip.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace socnav::firmware {
namespace {

constexpr double kCellPx = 16.0;
constexpr double kPanelPx = TimeStrip::kWindowSide * kCellPx;
constexpr double kGapPx = 14.0;
constexpr double kLabelPx = 34.0;  // two lines under each panel
constexpr double kMarginPx = 16.0;
constexpr std::size_t kColumns = 6;
constexpr double kLegendRowPx = 18.0;
constexpr const char* kAwareColour = "#28a03c";
constexpr const char* kUnawareColour = "#c82828";

template <std::size_t N>
TraceAction most_cycles(const std::array<std::uint32_t, N>& counts, std::uint32_t& cycles,
                        std::uint32_t& total) {
  std::size_t best = 0;
  total = 0;
  for (std::size_t a = 0; a < counts.size(); ++a) {
    total += counts[a];
    if (counts[a] > counts[best]) best = a;
  }
  cycles = counts[best];
  if (best == 0) return std::nullopt;
  return static_cast<planner::SocialAction>(best - 1);
}

}  // namespace

void TimeStrip::begin(const SimSession& session, double step_s, TraceSink* next) {
  session_ = &session;
  next_ = next;
  step_s_ = step_s > 0.0 ? step_s : 1.0;
  next_panel_s_ = 0.0;
  left_out_ = 0;
  panels_.clear();
}

void TimeStrip::write(const TraceCycle& cycle) {
  if (next_ != nullptr) next_->write(cycle);
  if (session_ == nullptr) return;
  if (cycle.t_s >= next_panel_s_) {
    next_panel_s_ += step_s_;
    if (panels_.size() == panels_.capacity()) {
      ++left_out_;
    } else {
      capture(cycle);
    }
  }
  if (left_out_ > 0 || panels_.size() == 0) return;  // the step is not drawn
  Panel& p = panels_[panels_.size() - 1];
  ++p.action_cycles[cycle.action ? 1 + static_cast<std::size_t>(*cycle.action) : 0];
  p.contacts += cycle.contacts_robot + cycle.contacts_walker;
}

void TimeStrip::capture(const TraceCycle& cycle) {
  Panel p;
  p.t_s = cycle.t_s;
  p.robot_x_m = cycle.robot_x_m;
  p.robot_y_m = cycle.robot_y_m;
  p.robot_yaw_rad = cycle.robot_yaw_rad;
  const planner::Navigation& nav = session_->firmware().navigation();
  const planner::PlanningGrid& grid = nav.grid();
  const planner::GridCell centre = grid.cell_at(cycle.robot_x_m, cycle.robot_y_m);
  p.centre_i = centre.i;
  p.centre_j = centre.j;
  const auto slot = [&](planner::GridCell c) {
    return static_cast<std::size_t>((c.j - centre.j + kWindowHalf) * kWindowSide +
                                    (c.i - centre.i + kWindowHalf));
  };
  const auto in_window = [&](planner::GridCell c) {
    return std::abs(c.i - centre.i) <= kWindowHalf && std::abs(c.j - centre.j) <= kWindowHalf;
  };
  for (int dj = -kWindowHalf; dj <= kWindowHalf; ++dj) {
    for (int di = -kWindowHalf; di <= kWindowHalf; ++di) {
      const planner::GridCell c{centre.i + di, centre.j + dj};
      p.blocked[slot(c)] = !grid.free(c);
    }
  }
  for (const planner::GridCell& c : nav.grid_path()) {
    if (in_window(c)) p.on_path[slot(c)] = true;
  }
  for (const TracePerson& person : cycle.people) {
    if (in_window(grid.cell_at(person.x_m, person.y_m))) (void)p.people.try_push_back(person);
  }
  (void)panels_.try_push_back(p);
}

hal::Status TimeStrip::write_svg(const char* path, const SimRunResult& result) const {
  if (session_ == nullptr || panels_.size() == 0) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument, "%s: the run has no steps to draw",
                            path);
  }
  std::FILE* out = std::fopen(path, "w");
  if (out == nullptr) {
    return hal::Error::make(hal::ErrorCode::kIo, "%s: cannot write: %s", path,
                            std::strerror(errno));
  }
  const planner::PlanningGrid& grid = session_->firmware().navigation().grid();
  const double res = grid.resolution_m();
  const double px_per_m = kCellPx / res;
  const std::size_t rows = (panels_.size() + kColumns - 1) / kColumns;
  const std::size_t columns = std::min(kColumns, panels_.size());
  const double width_px = std::max(2 * kMarginPx + columns * (kPanelPx + kGapPx) - kGapPx, 560.0);
  const double strip_px = rows * (kPanelPx + kLabelPx + kGapPx);
  const double height_px = kMarginPx + 20 + strip_px + 5 * kLegendRowPx + kMarginPx;
  std::fprintf(out,
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
               "font-family=\"sans-serif\" font-size=\"11\">\n"
               "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
               width_px, height_px);
  const hal::sim::Scenario& sc = session_->world().scenario();
  std::fprintf(out,
               "<text x=\"%.0f\" y=\"%.0f\" font-size=\"13\">%.*s, seed %llu: the local window "
               "at each step of %.2f s%s</text>\n",
               kMarginPx, kMarginPx + 8, static_cast<int>(sc.name.size()), sc.name.data(),
               static_cast<unsigned long long>(result.seed), step_s_,
               left_out_ > 0 ? " (the first steps only)" : "");
  const double top_px = kMarginPx + 20;
  for (std::size_t k = 0; k < panels_.size(); ++k) {
    const Panel& p = panels_[k];
    const double x0 = kMarginPx + (k % kColumns) * (kPanelPx + kGapPx);
    const double y0 = top_px + (k / kColumns) * (kPanelPx + kLabelPx + kGapPx);
    // The window's lower-left corner in metres: cell (centre - half) at its origin.
    const double wx_m = grid.origin_x_m() + (p.centre_i - kWindowHalf) * res;
    const double wy_m = grid.origin_y_m() + (p.centre_j - kWindowHalf) * res;
    const auto sx = [&](double x_m) { return x0 + (x_m - wx_m) * px_per_m; };
    const auto sy = [&](double y_m) { return y0 + kPanelPx - (y_m - wy_m) * px_per_m; };
    std::fprintf(out,
                 "<g><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
                 "fill=\"none\" stroke=\"%s\" stroke-width=\"%s\"/>\n",
                 x0, y0, kPanelPx, kPanelPx, p.contacts > 0 ? "#c82828" : "#808080",
                 p.contacts > 0 ? "3" : "1");
    for (int r = 0; r < kWindowSide; ++r) {  // r: rows from the bottom
      for (int c = 0; c < kWindowSide; ++c) {
        const std::size_t s = static_cast<std::size_t>(r * kWindowSide + c);
        const char* fill = p.blocked[s] ? "#404040" : p.on_path[s] ? "#f6d7a8" : "#ffffff";
        std::fprintf(out,
                     "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\" "
                     "stroke=\"#dddddd\" stroke-width=\"0.5\"/>\n",
                     x0 + c * kCellPx, y0 + kPanelPx - (r + 1) * kCellPx, kCellPx, kCellPx, fill);
      }
    }
    const double robot_r_px = session_->world().robot().limits().radius_m * px_per_m;
    std::fprintf(out,
                 "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"#1060e0\"/>"
                 "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\" "
                 "stroke-width=\"1.5\"/>\n",
                 sx(p.robot_x_m), sy(p.robot_y_m), robot_r_px, sx(p.robot_x_m), sy(p.robot_y_m),
                 sx(p.robot_x_m + 0.5 * res * std::cos(p.robot_yaw_rad)),
                 sy(p.robot_y_m + 0.5 * res * std::sin(p.robot_yaw_rad)));
    for (const TracePerson& person : p.people) {
      std::fprintf(out,
                   "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"%s\" stroke=\"black\" "
                   "stroke-width=\"%s\"/>\n",
                   sx(person.x_m), sy(person.y_m), hal::sim::SimPerson::kBodyRadiusM * px_per_m,
                   person.aware_true ? kAwareColour : kUnawareColour,
                   person.aware_est ? "2.5" : "0");
    }
    std::uint32_t cycles = 0, total = 0;
    const TraceAction action = most_cycles(p.action_cycles, cycles, total);
    std::fprintf(out,
                 "<text x=\"%.1f\" y=\"%.1f\">%zu: t %.1f s</text>"
                 "<text x=\"%.1f\" y=\"%.1f\">%s %u/%u%s</text></g>\n",
                 x0, y0 + kPanelPx + 13, k + 1, p.t_s, x0, y0 + kPanelPx + 27, to_string(action),
                 cycles, total, p.contacts > 0 ? ", contact" : "");
  }
  double y = top_px + strip_px + 4;
  const auto row = [&](const char* swatch, const char* text) {
    y += kLegendRowPx;
    std::fprintf(out, "%s<text x=\"%.1f\" y=\"%.1f\">%s</text>\n", swatch, kMarginPx + 24, y, text);
  };
  char swatch[256];
  std::snprintf(swatch, sizeof swatch, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"6\" fill=\"#1060e0\"/>",
                kMarginPx + 8, y + kLegendRowPx - 4);
  row(swatch, "the robot, its heading as a line; grey cells: walls; orange: the global path");
  std::snprintf(swatch, sizeof swatch, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"%s\"/>",
                kMarginPx + 8, y + kLegendRowPx - 4, kAwareColour);
  row(swatch, "a person aware of the robot (the world's truth)");
  std::snprintf(swatch, sizeof swatch, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"%s\"/>",
                kMarginPx + 8, y + kLegendRowPx - 4, kUnawareColour);
  row(swatch, "a person not aware of it; a black ring: the robot's G for them is +1");
  std::snprintf(swatch, sizeof swatch,
                "<rect x=\"%.1f\" y=\"%.1f\" width=\"12\" height=\"10\" fill=\"none\" "
                "stroke=\"#c82828\" stroke-width=\"3\"/>",
                kMarginPx + 2, y + kLegendRowPx - 10);
  row(swatch, "a step in which a contact began");
  row("", "under each panel: the step, its start, and the action most of its cycles took");
  std::fputs("</svg>\n", out);
  const bool ok = std::fclose(out) == 0;
  if (!ok) return hal::Error::make(hal::ErrorCode::kIo, "%s: write failed", path);
  return hal::Status::success();
}

}  // namespace socnav::firmware
