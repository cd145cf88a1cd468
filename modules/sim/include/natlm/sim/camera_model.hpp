#pragma once
// Pinhole camera on a robot: intrinsics, pose, pixel rays and the horizon line.
// Rotation: yaw (heading, CCW), then pitch (positive looks down), then roll about the optical axis
// (positive turns the camera's right side down, so the horizon's right end rises in the image).
#include "natlm/interfaces/camera.hpp"
#include "natlm/sim/rng.hpp"

namespace natlm::sim {

/// Intrinsics and mounting height. The Nao's top camera by default at 320x240.
struct CameraModel {
  CameraIntrinsics intr;
  /// Square pixels, principal point at the image centre, focal length from the horizontal FOV.
  static CameraModel fromFov(int width, int height, double hfov_deg, double height_m);
  [[nodiscard]] double hfovDeg() const;
};

/// Where the camera is and how it points. height_m <= 0 means "the camera model's height".
struct RobotPose {
  double x_m = 0.0, y_m = 0.0;
  double heading_deg = 0.0;  ///< direction of the optical axis projected on the floor, CCW from +x
  double pitch_deg = 0.0;    ///< positive looking down
  double roll_deg = 0.0;
  double height_m = 0.0;
};

/// Camera axes in the field frame: right (image +u), down (image +v), forward (optical axis).
struct CameraAxes {
  double right[3], down[3], fwd[3];
};
CameraAxes cameraAxes(const RobotPose& pose);

/// The true horizon (image of the horizontal plane through the camera, at infinity) as the
/// points at u = 0 and u = width - 1: v(u) = cy - fy (tan p + (u - cx)/fx sin r) / cos r.
HorizonLine trueHorizon(const CameraModel& cam, const RobotPose& pose);
/// The horizon as kinematics reports it: the true one for a pitch and roll off by the joint-angle
/// error (normal, sigmas in degrees) -- the report's "horizon error" (source report, section 5).
HorizonLine kinematicHorizon(const CameraModel& cam, const RobotPose& pose, double pitch_sigma_deg,
                             double roll_sigma_deg, Rng& rng);

/// Pose with the camera model's height filled in.
RobotPose withHeight(const RobotPose& pose, const CameraModel& cam);

}  // namespace natlm::sim
