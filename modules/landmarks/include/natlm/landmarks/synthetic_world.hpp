#pragma once
// A flat (1-D horizon) world for tests and the fallback evaluation: coloured vertical line segments
// seen at camera height, rendered into HorizonScans by casting one horizontal ray per column.
// It has exactly the geometry the stereo method relies on (bearings, parallax, occlusion) and
// nothing else, so failures of the method can be told apart from failures of the renderer.
#include <cstdint>
#include <vector>

#include "natlm/interfaces/horizon_scan.hpp"
#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks {

struct FlatSegment {
  double x0_m, y0_m, x1_m, y1_m;
  float y, u, v;  ///< colour, 0..255
  int id = 0;
};

struct FlatWorld {
  std::vector<FlatSegment> segments;
  /// Nearest hit of the ray from (x, y) along field bearing `bearing_deg`: range (m, +inf if none)
  /// and the segment index (-1 if none).
  double cast(double x_m, double y_m, double bearing_deg, int* segment = nullptr) const;
};

/// A room of walls at x = +-room_half_x, y = +-room_half_y, each split into coloured stretches
/// 0.4..2 m wide, plus `objects` free-standing boxes between the field and the walls. Deterministic for `seed`.
FlatWorld randomFlatWorld(std::uint64_t seed, double room_half_x_m = 6.5, double room_half_y_m = 5.0, int objects = 8);

struct FlatCamera {
  int cols = 320;
  double fx_px = 299.0;
  double cx_px = 159.5;
  int rows = 3;
  double noise_sigma = 0.0;  ///< Gaussian noise per sample and channel, grey levels
};

/// Renders the scan a camera at `pose` sees; `rng_state` drives the noise (xorshift, updated).
void renderFlatScan(const FlatWorld& world, const FlatCamera& cam, const Pose2& pose, std::uint64_t& rng_state,
                    HorizonScan& out);

}  // namespace natlm::landmarks
