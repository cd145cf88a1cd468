#include "surroundings.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <utility>

#include "natlm/core/angles.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/csv.hpp"

namespace natlm::heading::cli {

std::vector<float> loadSurroundings(const std::string& path, int bins, double resolution_deg,
                                    double max_gap_deg) {
  const auto t = dataset::CsvTable::read(path);
  for (const auto& e : t.skipped()) std::cerr << "warning: " << e << " (row skipped)\n";
  t.requireColumns({"bearing_deg", "distance_m"});
  std::vector<std::pair<double, double>> known;  // (bearing, distance)
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double b = t.number(r, "bearing_deg");
    if (b < 0.0 || b >= 360.0) throw InputError(path, t.lineOf(r), "bearing_deg", "must be in [0, 360)");
    const auto d = t.optionalNumber(r, "distance_m");
    if (!d) continue;
    if (!(*d > 0.0)) throw InputError(path, t.lineOf(r), "distance_m", "must be > 0 (or empty: unknown)");
    known.emplace_back(b, *d);
  }
  if (known.empty()) throw InputError(path, 0, "distance_m", "no known distance in the file");
  std::sort(known.begin(), known.end());
  std::vector<float> out(static_cast<std::size_t>(bins), 0.0f);
  const std::size_t n = known.size();
  for (int k = 0; k < bins; ++k) {
    const double b = k * resolution_deg;
    // The first known entry at or after b (circularly) and the one before it.
    auto it = std::lower_bound(known.begin(), known.end(), std::make_pair(b, -1.0));
    const std::size_t hi = it == known.end() ? 0 : static_cast<std::size_t>(it - known.begin());
    const std::size_t lo = (hi + n - 1) % n;
    const double span = wrap360(known[hi].first - known[lo].first), off = wrap360(b - known[lo].first);
    if (span == 0.0 || n == 1) {
      if (angularDistance(known[hi].first, b) <= max_gap_deg / 2)
        out[static_cast<std::size_t>(k)] = static_cast<float>(known[hi].second);
      continue;
    }
    if (span > max_gap_deg) continue;
    const double f = off / span;
    out[static_cast<std::size_t>(k)] =
        static_cast<float>((1.0 - f) * known[lo].second + f * known[hi].second);
  }
  return out;
}

}  // namespace natlm::heading::cli
