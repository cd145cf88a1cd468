#pragma once
// A framework's robot and person detector, simulated: the image boxes it would report for a frame
// (CameraFrame::occluders, frames.csv's `occluders` column). It sees the robots and people in view
// that no static object hides, within a range, each with a probability, its box edges noisy.
#include <cstdint>
#include <string>
#include <vector>

#include "natlm/interfaces/camera.hpp"
#include "natlm/sim/camera_model.hpp"
#include "natlm/sim/ground_truth.hpp"
#include "natlm/sim/world.hpp"

namespace natlm::sim {

struct DetectorParams {
  bool enabled = true;        ///< write the occluders column at all
  double probability = 0.9;   ///< chance a visible robot or person is reported, [0, 1]
  double box_sigma_px = 2.0;  ///< noise of each box edge, image pixels
  double range_max_m = 6.0;   ///< nothing farther is reported, metres
  /// False boxes per frame (on average; each a random box of 5-25% of the image's width and 20-80%
  /// of its height anywhere in the image), [0, 10].
  double false_rate = 0.0;
};

/// The detector's boxes for one frame (at most CameraFrame::kMaxOccluders, nearest first, then the
/// false ones), clipped to the image. `rng` draws the misses, the noise and the false boxes.
std::vector<ImageBox> detectOccluders(const CameraModel& cam, const RobotPose& pose,
                                      const std::vector<Occluder>& occluders, const StaticWorld& truth,
                                      const DetectorParams& p, Rng& rng);
/// The occluders cell (dataset/occluder_boxes.hpp) of those boxes, drawn from a random stream of their
/// own seeded with `seed`, so that the frame's other draws (and its image) do not depend on it.
std::string detectorCell(const CameraModel& cam, const RobotPose& pose,
                         const std::vector<Occluder>& occluders, const StaticWorld& truth,
                         const DetectorParams& p, std::uint64_t seed);

}  // namespace natlm::sim
