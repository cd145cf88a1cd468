#pragma once
// The ring as the viewer shows it: a PNG of the panorama, bearing 0 at the left to 360 at the right,
// each ring row stretched to `row_px` pixels; bins no calibration frame saw are grey.
#include <string>

#include "natlm/ring/ring.hpp"

namespace natlm::view {

/// PNG bytes of `ring`'s panorama (ring.bins columns, ring.rows x row_px rows).
std::string ringPanoramaPng(const ring::Ring& ring, int row_px = 12);

}  // namespace natlm::view
