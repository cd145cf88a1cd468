#pragma once
// The upper median (the n/2-th smallest of n values, 0-based): one order statistic shared by the
// modules' reports and estimates. docs/evaluate.md's scorers use the textbook median instead
// (modules/eval/src/stats.hpp: the mean of the two middle values for an even count).
#include <algorithm>
#include <cstddef>
#include <vector>

namespace natlm {

/// Upper median of `v` (reordered in place); `if_empty` when there is none.
inline double upperMedianInPlace(std::vector<double>& v, double if_empty) {
  if (v.empty()) return if_empty;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// Upper median of a copy of `v`; `if_empty` when there is none.
inline double upperMedian(std::vector<double> v, double if_empty) { return upperMedianInPlace(v, if_empty); }

}  // namespace natlm
