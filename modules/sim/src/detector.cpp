#include "natlm/sim/detector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "natlm/core/angles.hpp"
#include "natlm/dataset/occluder_boxes.hpp"
#include "natlm/sim/rng.hpp"
#include "natlm/sim/scene.hpp"

namespace natlm::sim {
std::vector<ImageBox> detectOccluders(const CameraModel& cam, const RobotPose& pose,
                                      const std::vector<Occluder>& occluders, const StaticWorld& truth,
                                      const DetectorParams& p, Rng& rng) {
  struct Seen {
    double range;
    ImageBox box;
  };
  std::vector<Seen> seen;
  const RobotPose at = withHeight(pose, cam);
  const CameraAxes ax = cameraAxes(at);
  const CameraIntrinsics& k = cam.intr;
  for (const Occluder& o : occluders) {
    const double dx = o.x_m - at.x_m, dy = o.y_m - at.y_m, range = std::hypot(dx, dy);
    // (the draws are made for every occluder, so one's fate does not shift the others')
    const bool reported = rng.chance(p.probability);
    const double n0 = rng.normal(), n1 = rng.normal(), n2 = rng.normal(), n3 = rng.normal();
    if (!reported || range > p.range_max_m || range < 1e-3) continue;
    // Hidden behind a static object at camera height: not seen.
    const double bearing = std::atan2(dy, dx) * kDegPerRad;
    double hx = 0.0, hy = 0.0;
    if (truth.hitPoint(at.x_m, at.y_m, bearing, at.height_m, hx, hy) &&
        std::hypot(hx - at.x_m, hy - at.y_m) < range - occluderExtent(o).radius_m)
      continue;
    // The bounding cylinder's rim at its foot and top, projected; points behind the camera dropped.
    const OccluderExtent e = occluderExtent(o);
    double u0 = 1e30, v0 = 1e30, u1 = -1e30, v1 = -1e30;
    int front = 0;
    for (int i = 0; i < 16; ++i) {
      const double a = i * std::numbers::pi / 8.0;
      const double px = o.x_m + e.radius_m * std::cos(a) - at.x_m,
                   py = o.y_m + e.radius_m * std::sin(a) - at.y_m;
      for (double z : {0.0, e.height_m}) {
        const double pz = z - at.height_m;
        const double xc = px * ax.right[0] + py * ax.right[1] + pz * ax.right[2];
        const double yc = px * ax.down[0] + py * ax.down[1] + pz * ax.down[2];
        const double zc = px * ax.fwd[0] + py * ax.fwd[1] + pz * ax.fwd[2];
        if (zc < 0.05) continue;
        ++front;
        const double u = k.cx + k.fx * xc / zc, v = k.cy + k.fy * yc / zc;
        u0 = std::min(u0, u);
        u1 = std::max(u1, u);
        v0 = std::min(v0, v);
        v1 = std::max(v1, v);
      }
    }
    if (front == 0) continue;
    const double s = p.box_sigma_px;
    u0 = std::max(0.0, u0 + s * n0);
    v0 = std::max(0.0, v0 + s * n1);
    u1 = std::min(k.width - 1.0, u1 + s * n2);
    v1 = std::min(k.height - 1.0, v1 + s * n3);
    if (u1 < u0 || v1 < v0) continue;  // (not in the image)
    seen.push_back({range, ImageBox{static_cast<float>(u0), static_cast<float>(v0), static_cast<float>(u1),
                                    static_cast<float>(v1)}});
  }
  std::sort(seen.begin(), seen.end(), [](const Seen& a, const Seen& b) { return a.range < b.range; });
  std::vector<ImageBox> out;
  for (const Seen& s : seen)
    if (static_cast<int>(out.size()) < CameraFrame::kMaxOccluders) out.push_back(s.box);
  // False boxes: as many as the whole part of the rate, one more with its fraction as probability.
  const int falseBoxes =
      static_cast<int>(p.false_rate) + (rng.chance(p.false_rate - std::floor(p.false_rate)) ? 1 : 0);
  for (int i = 0; i < falseBoxes; ++i) {
    const double w = rng.uniform(0.05, 0.25) * k.width, h = rng.uniform(0.2, 0.8) * k.height;
    const double u0 = rng.uniform(0.0, k.width - w), v0 = rng.uniform(0.0, k.height - h);
    if (static_cast<int>(out.size()) < CameraFrame::kMaxOccluders)
      out.push_back(ImageBox{static_cast<float>(u0), static_cast<float>(v0), static_cast<float>(u0 + w),
                             static_cast<float>(v0 + h)});
  }
  return out;
}

std::string detectorCell(const CameraModel& cam, const RobotPose& pose,
                         const std::vector<Occluder>& occluders, const StaticWorld& truth,
                         const DetectorParams& p, std::uint64_t seed) {
  Rng rng(seed);
  return dataset::formatOccluderBoxes(detectOccluders(cam, pose, occluders, truth, p, rng));
}

}  // namespace natlm::sim
