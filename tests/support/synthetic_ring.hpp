// A made-up ring for tests that need one on disk: three Y, two U and five V cycles around the
// circle (a scan of it is not uniform), 0.25-degree bins, one row.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

#include "natlm/ring/ring.hpp"

namespace natlm::testsupport {

inline ring::Ring syntheticRing() {
  ring::Ring r;
  r.resolution_deg = 0.25;
  r.bins = 1440;
  r.rows = 1;
  r.row_offset_px = {0.0f};
  for (int k = 0; k < r.bins; ++k) {
    const double a = k * 0.25 * 3.14159265358979 / 180.0;
    r.y.push_back(static_cast<float>(128 + 90 * std::sin(3 * a)));
    r.u.push_back(static_cast<float>(128 + 40 * std::cos(2 * a)));
    r.v.push_back(static_cast<float>(128 + 30 * std::sin(5 * a)));
  }
  r.weight.assign(static_cast<std::size_t>(r.bins), 1.0f);
  r.stability.assign(static_cast<std::size_t>(r.bins), 1.0f);
  return r;
}

/// Writes syntheticRing() to `path` (ring::saveRing: atomic).
inline void writeSyntheticRing(const std::string& path) { ring::saveRing(syntheticRing(), path); }

}  // namespace natlm::testsupport
