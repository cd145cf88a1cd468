#pragma once
// Internal to modules/sim: the field-feature detector model of the match simulation.
#include <vector>

#include "natlm/sim/match.hpp"
#include "natlm/sim/rng.hpp"

namespace natlm::sim::detail {

/// Appends what robot `self` (camera pose cams[self], turned head_yaw_deg against its body) reports
/// at time t_s: each feature in the horizontal and vertical field of view and in range, not hidden
/// behind another robot, with probability detect_probability, with range and bearing noise; plus
/// false positives. Bearings in the robot (body) frame, as a framework's vision gives them.
void observe(const std::vector<FieldFeature>& features, const std::vector<RobotPose>& cams,
             double head_yaw_deg, std::size_t self, double t_s, const SimParams& params, Rng& rng,
             std::vector<FeatureObservation>& out);

}  // namespace natlm::sim::detail
