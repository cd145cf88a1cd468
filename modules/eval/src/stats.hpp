#pragma once
// Order statistics shared by the scorers (private header). Definitions in docs/evaluate.md.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace natlm::eval::detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Median; the mean of the two middle values for an even count; NaN when empty.
inline double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Nearest-rank percentile (q in (0, 1]): the ceil(q*n)-th smallest value; NaN when empty.
inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()) - 1e-9));
  rank = std::clamp<std::size_t>(rank, 1, v.size());
  return v[rank - 1];
}

inline double mean(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

/// 100 * part / whole; NaN for an empty whole.
inline double pct(std::size_t part, std::size_t whole) {
  return whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : kNaN;
}

}  // namespace natlm::eval::detail
