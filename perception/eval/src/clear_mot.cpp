#include "socnav/perception/clear_mot.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::perception {

int ClearMot::previous_of(std::uint32_t truth_id) const {
  for (std::size_t i = 0; i < last_count_; ++i) {
    if (last_[i].truth == truth_id) return static_cast<int>(i);
  }
  return -1;
}

void ClearMot::frame(std::span<const MotObject> truth, std::span<const MotObject> hypotheses) {
  truth = truth.first(std::min(truth.size(), kMaxObjects));
  hypotheses = hypotheses.first(std::min(hypotheses.size(), kMaxObjects));
  ++counts_.frames;
  counts_.ground_truth += truth.size();
  std::array<int, kMaxObjects> truth_to_hyp{};
  truth_to_hyp.fill(-1);
  std::array<bool, kMaxObjects> hyp_taken{};
  const auto distance = [&](std::size_t t, std::size_t h) {
    return std::hypot(truth[t].x_m - hypotheses[h].x_m, truth[t].y_m - hypotheses[h].y_m);
  };
  // Correspondences that still hold.
  for (std::size_t t = 0; t < truth.size(); ++t) {
    const int p = previous_of(truth[t].id);
    if (p < 0) continue;
    for (std::size_t h = 0; h < hypotheses.size(); ++h) {
      if (hyp_taken[h] || hypotheses[h].id != last_[static_cast<std::size_t>(p)].hypothesis)
        continue;
      if (distance(t, h) <= threshold_m_) {
        truth_to_hyp[t] = static_cast<int>(h);
        hyp_taken[h] = true;
      }
      break;
    }
  }
  // The rest by minimum total distance within the threshold.
  std::array<std::size_t, kMaxObjects> free_truth{}, free_hyp{};
  std::size_t nt = 0, nh = 0;
  for (std::size_t t = 0; t < truth.size(); ++t) {
    if (truth_to_hyp[t] < 0) free_truth[nt++] = t;
  }
  for (std::size_t h = 0; h < hypotheses.size(); ++h) {
    if (!hyp_taken[h]) free_hyp[nh++] = h;
  }
  constexpr double kForbidden = 1e9;
  std::array<int, kMaxObjects> pairs{};
  assignment_.solve(
      static_cast<int>(nt), static_cast<int>(nh),
      [&](int r, int c) {
        const double d = distance(free_truth[static_cast<std::size_t>(r)],
                                  free_hyp[static_cast<std::size_t>(c)]);
        return d <= threshold_m_ ? d : kForbidden;
      },
      kForbidden, pairs);
  for (std::size_t r = 0; r < nt; ++r) {
    if (pairs[r] < 0) continue;
    const std::size_t t = free_truth[r];
    const std::size_t h = free_hyp[static_cast<std::size_t>(pairs[r])];
    truth_to_hyp[t] = static_cast<int>(h);
    hyp_taken[h] = true;
    const int p = previous_of(truth[t].id);
    if (p >= 0 && last_[static_cast<std::size_t>(p)].hypothesis != hypotheses[h].id)
      ++counts_.id_switches;
  }
  for (std::size_t t = 0; t < truth.size(); ++t) {
    if (truth_to_hyp[t] < 0) {
      ++counts_.misses;
      continue;
    }
    const std::size_t h = static_cast<std::size_t>(truth_to_hyp[t]);
    ++counts_.matches;
    counts_.distance_sum_m += distance(t, h);
    const int p = previous_of(truth[t].id);
    if (p >= 0) {
      last_[static_cast<std::size_t>(p)].hypothesis = hypotheses[h].id;
    } else if (last_count_ < last_.size()) {
      last_[last_count_++] = Correspondence{truth[t].id, hypotheses[h].id};
    }
  }
  for (std::size_t h = 0; h < hypotheses.size(); ++h)
    counts_.false_positives += hyp_taken[h] ? 0 : 1;
}

}  // namespace socnav::perception
