#pragma once
// A picture of a calibrated ring, to check a calibration by eye: the panorama as the centre spot sees
// it, the gaps no frame covered, how well overlapping frames agreed, and the distances if the ring
// knows them (natlm ring build --picture, natlm ring show; README "Calibrating a ring").
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "natlm/ring/ring.hpp"

namespace natlm::ring {

struct RingPictureStyle {
  int px_per_deg = 4;        ///< picture columns per degree of bearing, [1, 40]
  int band_height_px = 120;  ///< height of the panorama (the ring's rows stretched to it), pixels, [8, 2000]
};

/// The panorama, bearing 360 at the left edge and 0 at the right (as a camera turning from left to
/// right sees it: bearings grow counter-clockwise), ticks and labels every 30 degrees; gap bins
/// hatched in red; under it the stability of every bin (0..1, bar height, green to red) and, for a
/// ring that knows distances, the distance of the surroundings (0 m to the largest); a title with the
/// ring's figures above, the bearing axis's label (degrees) and a legend of the marks under it. BGR8.
/// Throws std::invalid_argument for an empty ring or a style out of range.
cv::Mat renderRingPicture(const Ring& ring, const RingPictureStyle& style = {});

/// The column of the panorama (renderRingPicture) at which bearing `deg` is drawn.
int ringPictureColumn(double deg, const RingPictureStyle& style);

/// The ring as the centre spot sees it along `bearing_deg` (one picture column per entry, any
/// order, e.g. a camera's columns at a hypothesised centre-heading): the nearest bin of every row,
/// the rows stretched to `height_px`, gap bins hatched in red. BGR8. Throws std::invalid_argument for
/// an empty ring, no bearings or a height outside [1, 2000].
cv::Mat renderRingView(const Ring& ring, const std::vector<double>& bearing_deg, int height_px);

}  // namespace natlm::ring
