#pragma once
// Systematic resampling (Kitagawa 1996): `count` draws evenly spaced along the cumulative
// weights, from one uniform offset. Lower variance than independent draws, O(n + count), and
// deterministic for the random generator. `weight(i)` gives item i's weight (the weights sum to
// one); `emit(n, i)` receives draw n's item.
#include <cstddef>

#include "socnav/hal/random.hpp"

namespace socnav::planner {

template <typename Weight, typename Emit>
void systematic_resample(std::size_t items, std::size_t count, hal::Random& rng, Weight&& weight,
                         Emit&& emit) {
  if (items == 0 || count == 0) return;
  const double step = 1.0 / static_cast<double>(count);
  double u = rng.uniform() * step;
  double cumulative = weight(std::size_t{0});
  std::size_t i = 0;
  for (std::size_t n = 0; n < count; ++n) {
    while (u > cumulative && i + 1 < items) cumulative += weight(++i);
    emit(n, i);
    u += step;
  }
}

}  // namespace socnav::planner
