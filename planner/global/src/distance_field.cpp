#include "socnav/planner/distance_field.hpp"

#include <algorithm>
#include <limits>

namespace socnav::planner {
namespace {

// One-dimensional squared distance transform of a sampled function: d[p] = min_q (p - q)^2 + f[q],
// by the lower envelope of the parabolas rooted at each q.
void distance_transform_1d(const std::vector<double>& f, std::vector<double>& d,
                           std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto intersection = [&](int q, int r) {
    return ((f[q] + 1.0 * q * q) - (f[r] + 1.0 * r * r)) / (2.0 * q - 2.0 * r);
  };
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    double s = intersection(q, v[k]);
    while (k > 0 && s <= z[k]) {
      --k;
      s = intersection(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

void squared_distance_transform(std::size_t width, std::size_t height, std::vector<double>& grid) {
  const std::size_t n = std::max(width, height);
  std::vector<double> f, d, z(n + 1);
  std::vector<int> v(n);
  // The squared distance separates: transform every column, then every row. A line is `length`
  // values `step` apart, the lines `stride` apart.
  const auto transform_lines = [&](std::size_t lines, std::size_t length, std::size_t stride,
                                   std::size_t step) {
    f.resize(length);
    d.resize(length);
    for (std::size_t line = 0; line < lines; ++line) {
      for (std::size_t k = 0; k < length; ++k) f[k] = grid[line * stride + k * step];
      distance_transform_1d(f, d, v, z);
      for (std::size_t k = 0; k < length; ++k) grid[line * stride + k * step] = d[k];
    }
  };
  transform_lines(width, height, 1, width);
  transform_lines(height, width, width, 1);
}

}  // namespace socnav::planner
