#include "natlm/sim/camera_model.hpp"

#include <cmath>

#include "natlm/core/angles.hpp"

namespace natlm::sim {

CameraModel CameraModel::fromFov(int width, int height, double hfov_deg, double height_m) {
  CameraModel m;
  m.intr.width = width;
  m.intr.height = height;
  m.intr.fx = m.intr.fy = (width / 2.0) / std::tan(hfov_deg * kRadPerDeg / 2.0);
  m.intr.cx = (width - 1) / 2.0;
  m.intr.cy = (height - 1) / 2.0;
  m.intr.height_m = height_m;
  return m;
}

double CameraModel::hfovDeg() const { return 2.0 * std::atan((intr.width / 2.0) / intr.fx) * kDegPerRad; }

CameraAxes cameraAxes(const RobotPose& pose) {
  const double h = pose.heading_deg * kRadPerDeg, p = pose.pitch_deg * kRadPerDeg, r = pose.roll_deg * kRadPerDeg;
  const double ch = std::cos(h), sh = std::sin(h), cp = std::cos(p), sp = std::sin(p), cr = std::cos(r),
               sr = std::sin(r);
  // Robot frame (X forward, Y left, Z up): level camera right = -Y, down = -Z, forward = X.
  // Pitch down by p: fwd = (cp, 0, -sp), down = (-sp, 0, -cp). Roll r: right' = cr right + sr down,
  // down' = -sr right + cr down. Then yaw by h about Z.
  const double fr[3] = {cp, 0.0, -sp};
  const double dn[3] = {-sp, 0.0, -cp};
  const double rt[3] = {0.0, -1.0, 0.0};
  double right[3], down[3];
  for (int k = 0; k < 3; ++k) {
    right[k] = cr * rt[k] + sr * dn[k];
    down[k] = -sr * rt[k] + cr * dn[k];
  }
  auto yaw = [&](const double v[3], double out[3]) {
    out[0] = ch * v[0] - sh * v[1];
    out[1] = sh * v[0] + ch * v[1];
    out[2] = v[2];
  };
  CameraAxes a{};
  yaw(right, a.right);
  yaw(down, a.down);
  yaw(fr, a.fwd);
  return a;
}

namespace {
HorizonLine horizonFor(const CameraModel& cam, double pitch_deg, double roll_deg) {
  const double tp = std::tan(pitch_deg * kRadPerDeg), sr = std::sin(roll_deg * kRadPerDeg),
               cr = std::cos(roll_deg * kRadPerDeg);
  const CameraIntrinsics& k = cam.intr;
  auto v = [&](double u) { return k.cy - k.fy * (tp + (u - k.cx) / k.fx * sr) / cr; };
  const double u1 = k.width - 1.0;
  return HorizonLine{0.0, v(0.0), u1, v(u1)};
}
}  // namespace

HorizonLine trueHorizon(const CameraModel& cam, const RobotPose& pose) {
  return horizonFor(cam, pose.pitch_deg, pose.roll_deg);
}

HorizonLine kinematicHorizon(const CameraModel& cam, const RobotPose& pose, double pitch_sigma_deg,
                             double roll_sigma_deg, Rng& rng) {
  const double dp = pitch_sigma_deg * rng.normal(), dr = roll_sigma_deg * rng.normal();
  return horizonFor(cam, pose.pitch_deg + dp, pose.roll_deg + dr);
}

RobotPose withHeight(const RobotPose& pose, const CameraModel& cam) {
  RobotPose p = pose;
  if (p.height_m <= 0.0) p.height_m = cam.intr.height_m;
  return p;
}

}  // namespace natlm::sim
