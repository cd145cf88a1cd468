#pragma once
// Camera representations: intrinsics, the kinematic horizon line and a camera frame.
// Framework-neutral: plain values and a non-owning image view, no OpenCV in this header.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace natlm {

/// Pinhole intrinsics with square pixels (dataset-format.md, "Conventions").
struct CameraIntrinsics {
  int width = 0;          ///< pixels
  int height = 0;         ///< pixels
  double fx = 0.0;        ///< focal length, pixels
  double fy = 0.0;        ///< focal length, pixels
  double cx = 0.0;        ///< principal point, pixels (origin at the top-left pixel centre)
  double cy = 0.0;        ///< principal point, pixels
  double height_m = 0.5;  ///< camera height above the floor, metres
};

/// Two points of the horizon line in the image, as kinematics reports it (pixels).
struct HorizonLine {
  double u0 = 0.0, v0 = 0.0, u1 = 0.0, v1 = 0.0;
};

enum class PixelFormat : std::uint8_t {
  kBgr8,  ///< 3 bytes per pixel, B G R (OpenCV's default)
  kYuyv,  ///< YUV422 as a Nao camera delivers it: Y0 U Y1 V per two pixels
};

/// Non-owning view of an image buffer.
struct ImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;           ///< pixels
  int height = 0;          ///< pixels
  std::size_t stride = 0;  ///< bytes per row
  PixelFormat format = PixelFormat::kBgr8;
};

/// An image region (pixels, both corners inclusive: u0 <= u1, v0 <= v1) where the framework's own
/// detector found something that is not part of the static surroundings: a robot, a person.
struct ImageBox {
  float u0 = 0.0f, v0 = 0.0f, u1 = 0.0f, v1 = 0.0f;
};

/// A head yaw (camera against body, degrees) a robot's kinematics can report: finite, within
/// -180..180. The one rule every consumer of CameraFrame::head_yaw_deg and
/// HeadingLikelihood::camera_yaw_deg checks.
[[nodiscard]] inline bool validHeadYaw(double deg) { return std::fabs(deg) <= 180.0; }

/// One camera frame: what the horizon module consumes.
struct CameraFrame {
  static constexpr int kMaxOccluders = 16;
  std::int64_t stamp_us = 0;  ///< capture time, microseconds (host clock)
  std::uint8_t player = 0;    ///< player number 1..7 (0 = unknown)
  ImageView image;
  HorizonLine horizon;  ///< from kinematics: close to, not exactly, the true horizon
  CameraIntrinsics intrinsics;
  /// From kinematics: the optical axis's yaw relative to the robot's body (its heading, the pose's
  /// theta), degrees, counter-clockwise, [-180, 180]: the head's yaw at capture. 0 with the head
  /// straight. The heading likelihood is over the camera's centre-heading; this is how a consumer
  /// relates it to the body (HeadingLikelihood::camera_yaw_deg).
  float head_yaw_deg = 0.0f;
  /// Optional: what the framework's detectors found in this frame that the ring did not record
  /// (robots, people), the first n_occluders boxes; the horizon sampler ignores the band's samples
  /// inside them. None: the default.
  int n_occluders = 0;
  std::array<ImageBox, kMaxOccluders> occluders{};
};

}  // namespace natlm
