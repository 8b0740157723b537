#pragma once
// Minimum-cost assignment (Kuhn 1955, Munkres 1957) in the shortest-augmenting-path form with
// row and column potentials: O(n^2 m) for n rows and m columns, iterative, in fixed storage.
// Rows may outnumber columns or the reverse: the smaller side is assigned fully. A pair whose
// cost is at least `forbidden` is never kept (the gate): such rows come back unassigned. Make
// `forbidden` larger than any sum of allowed costs, so the gate never trades a valid pair away.
#include <array>
#include <cstdint>
#include <limits>

namespace socnav::perception {

template <std::size_t Capacity>
class Assignment {
 public:
  static constexpr int kUnassigned = -1;

  // cost(r, c) for r < rows, c < cols (both at most Capacity). row_to_col[r] is the column of row
  // r or kUnassigned. Returns the total cost of the kept pairs.
  template <typename Cost>
  double solve(int rows, int cols, Cost&& cost, double forbidden,
               std::array<int, Capacity>& row_to_col) {
    for (int r = 0; r < static_cast<int>(Capacity); ++r) row_to_col[r] = kUnassigned;
    if (rows <= 0 || cols <= 0) return 0.0;
    // The algorithm wants rows <= cols; solve the transpose otherwise.
    const bool transposed = rows > cols;
    const int n = transposed ? cols : rows;
    const int m = transposed ? rows : cols;
    const auto at = [&](int i, int j) {  // 1-based, on the possibly transposed matrix
      const double c = transposed ? cost(j - 1, i - 1) : cost(i - 1, j - 1);
      return c < forbidden ? c : forbidden;  // gated pairs cost the same large amount
    };
    constexpr double kInf = std::numeric_limits<double>::infinity();
    u_.fill(0.0);
    v_.fill(0.0);
    p_.fill(0);
    way_.fill(0);
    for (int i = 1; i <= n; ++i) {
      p_[0] = i;
      int j0 = 0;
      minv_.fill(kInf);
      used_.fill(false);
      // Each row is placed by growing a tree of tight edges; at most m + 1 steps.
      for (int steps = 0; steps <= m; ++steps) {
        used_[j0] = true;
        const int i0 = p_[j0];
        double delta = kInf;
        int j1 = 0;
        for (int j = 1; j <= m; ++j) {
          if (used_[j]) continue;
          const double reduced = at(i0, j) - u_[i0] - v_[j];
          if (reduced < minv_[j]) {
            minv_[j] = reduced;
            way_[j] = j0;
          }
          if (minv_[j] < delta) {
            delta = minv_[j];
            j1 = j;
          }
        }
        for (int j = 0; j <= m; ++j) {
          if (used_[j]) {
            u_[p_[j]] += delta;
            v_[j] -= delta;
          } else {
            minv_[j] -= delta;
          }
        }
        j0 = j1;
        if (p_[j0] == 0) break;
      }
      // Augment along the way back to the root; bounded by the tree's size.
      for (int steps = 0; steps <= m && j0 != 0; ++steps) {
        const int j1 = way_[j0];
        p_[j0] = p_[j1];
        j0 = j1;
      }
    }
    double total = 0.0;
    for (int j = 1; j <= m; ++j) {
      const int i = p_[j];
      if (i == 0) continue;
      const double c = at(i, j);
      if (c >= forbidden) continue;  // only reached through the gate: not a match
      total += c;
      const int row = transposed ? j - 1 : i - 1;
      const int col = transposed ? i - 1 : j - 1;
      row_to_col[row] = col;
    }
    return total;
  }

 private:
  std::array<double, Capacity + 1> u_{}, v_{}, minv_{};
  std::array<int, Capacity + 1> p_{}, way_{};
  std::array<bool, Capacity + 1> used_{};
};

}  // namespace socnav::perception
