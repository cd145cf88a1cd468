#pragma once
// HeadingLikelihood: a distribution over the centre-heading (dataset-format.md).
#include <array>
#include <cstdint>
#include <vector>

namespace natlm {

/// One mode of the distribution: a peak with its mass.
struct HeadingMode {
  float centre_heading_deg = 0.0f;  ///< [0, 360)
  float mass = 0.0f;                ///< probability within +-spread of the peak, 0..1
  float spread_deg = 0.0f;          ///< circular standard deviation of the mode, degrees
};

/// Entry k of `p` is the probability that the centre-heading lies within half a bin of
/// k * 360 / N degrees. `p` sums to 1. `confidence` is 0 for a flat (uninformative) distribution
/// and approaches 1 when the mass is concentrated.
struct HeadingLikelihood {
  static constexpr int kDefaultBins = 360;
  static constexpr int kMaxModes = 4;

  std::int64_t stamp_us = 0;
  std::uint8_t player = 0;
  std::vector<float> p;  ///< [N], non-negative, sums to 1
  float confidence = 0.0f;
  int n_modes = 0;
  std::array<HeadingMode, kMaxModes> modes{};
  /// The camera's yaw relative to the robot's body when the frame was taken (CameraFrame::
  /// head_yaw_deg), degrees, [-180, 180]: `p` is over the centre-heading of the camera's optical
  /// axis, which points at the body's heading plus this.
  float camera_yaw_deg = 0.0f;
  /// How far the horizon the estimator found in the image lies below the kinematic horizon it was
  /// given, degrees of pitch (negative: above). A firmware can add it to its kinematic pitch (a head
  /// calibration that is off shows as a steady value). 0 when the method does not estimate it or
  /// the view said nothing.
  float horizon_offset_deg = 0.0f;

  [[nodiscard]] int bins() const { return static_cast<int>(p.size()); }
  [[nodiscard]] double binWidthDeg() const { return 360.0 / static_cast<double>(p.size()); }
};

}  // namespace natlm
