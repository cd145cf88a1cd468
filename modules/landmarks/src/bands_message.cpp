#include "natlm/landmarks/bands_message.hpp"

#include <algorithm>
#include <cmath>

#include "natlm/core/angles.hpp"

namespace natlm::landmarks {
namespace {

// Field bearing in [0, 360) as a float: rounding a value just below 360 to float may give 360.
float fieldBearing(double deg) {
  const auto f = static_cast<float>(wrap360(deg));
  return f >= 360.0f ? 0.0f : f;
}

bool finite(const natlm::ColourBand& b) {
  return std::isfinite(b.bearing_start_deg) && std::isfinite(b.bearing_end_deg) && std::isfinite(b.y) &&
         std::isfinite(b.u) && std::isfinite(b.v);
}

}  // namespace

ColourBands toMessage(std::uint8_t player, std::uint8_t team, std::int64_t stamp_us, const Pose2& pose,
                      const std::vector<ColourBand>& bands) {
  ColourBands m;
  m.stamp_us = stamp_us;
  m.team = team;
  m.player = player;
  m.x_m = static_cast<float>(pose.x_m);
  m.y_m = static_cast<float>(pose.y_m);
  m.theta_deg = fieldBearing(pose.heading_deg);
  const std::size_t n = std::min(bands.size(), static_cast<std::size_t>(ColourBands::kMax));
  m.n = static_cast<int>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ColourBand& b = bands[i];
    natlm::ColourBand& o = m.bands[i];
    // Bearings are added to the heading as sent (the float), so the receiver's subtraction
    // recovers the relative bearing to float precision (and exactly for the shared edges).
    o.bearing_start_deg = fieldBearing(static_cast<double>(m.theta_deg) + b.bearing_left_deg);
    o.bearing_end_deg = fieldBearing(static_cast<double>(m.theta_deg) + b.bearing_right_deg);
    o.y = b.y;
    o.u = b.u;
    o.v = b.v;
  }
  return m;
}

bool fromMessage(const ColourBands& msg, Pose2& pose, std::vector<ColourBand>& bands) {
  if (bands.capacity() < static_cast<std::size_t>(ColourBands::kMax)) bands.reserve(ColourBands::kMax);
  bands.clear();
  bool complete = msg.n >= 0 && msg.n <= ColourBands::kMax;
  const int n = std::clamp(msg.n, 0, ColourBands::kMax);
  pose.x_m = msg.x_m;
  pose.y_m = msg.y_m;
  pose.heading_deg = msg.theta_deg;
  int col = 0;
  for (int i = 0; i < n; ++i) {
    const natlm::ColourBand& m = msg.bands[static_cast<std::size_t>(i)];
    if (!finite(m)) {
      complete = false;
      continue;
    }
    ColourBand b;
    b.bearing_left_deg =
        static_cast<float>(wrap180(static_cast<double>(m.bearing_start_deg) - msg.theta_deg));
    b.bearing_right_deg = static_cast<float>(wrap180(static_cast<double>(m.bearing_end_deg) - msg.theta_deg));
    b.y = m.y;
    b.u = m.u;
    b.v = m.v;
    // Touching the previous band: its right edge is this band's left edge.
    const bool touches = !bands.empty() && angularDistance(bands.back().bearing_right_deg,
                                                           b.bearing_left_deg) < kTouchToleranceDeg;
    if (!bands.empty()) bands.back().open_right = !touches;
    b.open_left = !touches;
    b.open_right = true;                    // until a touching successor closes it
    b.first_col = touches ? col : col + 1;  // a gap of one ordinal column between bands that do not touch
    b.last_col = b.first_col;
    col = b.last_col + 1;
    bands.push_back(b);
  }
  return complete;
}

}  // namespace natlm::landmarks
