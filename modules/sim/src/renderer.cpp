#include "natlm/sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "natlm/core/angles.hpp"

namespace natlm::sim {
namespace {
constexpr double kPi = std::numbers::pi;
double wrapPi(double a) {
  while (a >= kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}
}  // namespace

Renderer::Renderer(const World& world, const CameraModel& cam, int max_occluders)
    : world_(world), cam_(cam), prims_static_(buildStaticPrims(world)) {
  // A person is 3 prims, a robot 3: reserve for the worst case so setOccluders never allocates.
  max_prims_ = prims_static_.size() + 3 * static_cast<std::size_t>(std::max(0, max_occluders));
  prims_.reserve(max_prims_);
  prims_ = prims_static_;
  // Two bins per pixel column, with room for the spread a rolled and pitched camera adds.
  max_bins_ = 4 * cam.intr.width + 64;
  hits_.resize(static_cast<std::size_t>(max_bins_) * kMaxHits);
  hit_count_.resize(static_cast<std::size_t>(max_bins_));
  fimg_.create(cam.intr.height, cam.intr.width, CV_32FC3);
  out_.create(cam.intr.height, cam.intr.width, CV_8UC3);
  row_tmp_.resize(static_cast<std::size_t>(cam.intr.width + 1) * 3);
  vignette_.resize(static_cast<std::size_t>(cam.intr.width) * static_cast<std::size_t>(cam.intr.height));
  // Vignetting profile 1 - r^2 (r = 1 at the corners); scaled by the frame's strength later.
  const double rmax2 = cam.intr.cx * cam.intr.cx + cam.intr.cy * cam.intr.cy;
  for (int v = 0; v < cam.intr.height; ++v)
    for (int u = 0; u < cam.intr.width; ++u) {
      const double du = u - cam.intr.cx, dv = v - cam.intr.cy;
      vignette_[static_cast<std::size_t>(v * cam.intr.width + u)] =
          static_cast<float>((du * du + dv * dv) / rmax2);
    }
  buildFloorMap();
}

void Renderer::rayOf(double u, double v, double& a, double& b) const {
  const CameraIntrinsics& k = cam_.intr;
  a = (u - k.cx) / k.fx;
  b = (v - k.cy) / k.fy;
  if (k1_ == 0.0) return;
  // x_d = x_u (1 + k1 r_u^2): the undistorted radius by a few fixed-point steps (|k1| r^2 is small).
  const double rd2 = a * a + b * b;
  double f = 1.0;
  for (int i = 0; i < 4; ++i) f = 1.0 / (1.0 + k1_ * rd2 * f * f);
  a *= f;
  b *= f;
}

void Renderer::setOccluders(const std::vector<Occluder>& occluders) {
  prims_.resize(prims_static_.size());
  const std::size_t room = (max_prims_ - prims_static_.size()) / 3;
  if (occluders.size() <= room) {
    appendOccluderPrims(occluders, prims_);
  } else {
    const std::vector<Occluder> head(occluders.begin(), occluders.begin() + static_cast<long>(room));
    appendOccluderPrims(head, prims_);
  }
}

void Renderer::castBins(const RobotPose& pose, int v_min, int v_max) {
  const CameraIntrinsics& k = cam_.intr;
  const CameraAxes ax = cameraAxes(pose);
  const double heading = pose.heading_deg * kRadPerDeg;
  // Bearing span of the image: extremes lie on its border (the nadir is never in view).
  double lo = 1e9, hi = -1e9;
  auto consider = [&](double u, double v) {
    double a = 0, b = 0;
    rayOf(u, v, a, b);
    const double dx = ax.fwd[0] + a * ax.right[0] + b * ax.down[0];
    const double dy = ax.fwd[1] + a * ax.right[1] + b * ax.down[1];
    const double rel = wrapPi(std::atan2(dy, dx) - heading);
    lo = std::min(lo, rel), hi = std::max(hi, rel);
  };
  // The whole frame's span even for a band: the bins, and so every pixel, come out the same as in
  // a full render (a band is a crop, not an approximation).
  (void)v_min, (void)v_max;
  const int v_last = k.height - 1;
  for (int u = 0; u < k.width; u += 4) consider(u, 0), consider(u, v_last);
  for (int v = 0; v <= v_last; v += 4) consider(0, v), consider(k.width - 1, v);
  consider(k.width - 1, 0), consider(k.width - 1, v_last);
  const double margin = 2.0 / k.fx;
  lo -= margin, hi += margin;
  bin_rad_ = std::max(0.5 / k.fx, (hi - lo) / (max_bins_ - 1));
  bins_ = std::min(max_bins_, static_cast<int>((hi - lo) / bin_rad_) + 2);
  rel_min_rad_ = lo;
  for (int i = 0; i < bins_; ++i) {
    const double th = heading + lo + i * bin_rad_;
    const double dx = std::cos(th), dy = std::sin(th);
    Hit* slots = &hits_[static_cast<std::size_t>(i) * kMaxHits];
    int n = 0;
    Hit h;
    for (std::size_t pi = 0; pi < prims_.size(); ++pi) {
      if (!intersect(prims_[pi], pose.x_m, pose.y_m, dx, dy, h)) continue;
      h.prim = static_cast<int>(pi);
      // Insertion into the sorted slots; the farthest falls off when full.
      if (n == kMaxHits && h.rho_in_m >= slots[n - 1].rho_in_m) continue;
      int j = n < kMaxHits ? n++ : n - 1;
      while (j > 0 && slots[j - 1].rho_in_m > h.rho_in_m) {
        slots[j] = slots[j - 1];
        --j;
      }
      slots[j] = h;
    }
    // Nothing behind the nearest wall is visible.
    for (int j = 0; j < n; ++j)
      if (prims_[static_cast<std::size_t>(slots[j].prim)].is_wall) {
        n = j + 1;
        break;
      }
    hit_count_[static_cast<std::size_t>(i)] = n;
  }
}

void Renderer::shadeRows(const RobotPose& pose, int v_min, int v_max) {
  const CameraIntrinsics& k = cam_.intr;
  const CameraAxes ax = cameraAxes(pose);
  const double heading = pose.heading_deg * kRadPerDeg;
  const double H = pose.height_m, ceil_h = world_.room.height_m;
  const Colour ceiling = world_.room.ceiling;
  const double inv_bin = 1.0 / bin_rad_;
  for (int v = v_min; v <= v_max; ++v) {
    auto* row = fimg_.ptr<float>(v);
    for (int u = 0; u < k.width; ++u) {
      double a = 0, b = 0;
      rayOf(u, v, a, b);
      const double dx = ax.fwd[0] + a * ax.right[0] + b * ax.down[0];
      const double dy = ax.fwd[1] + a * ax.right[1] + b * ax.down[1];
      const double dz = ax.fwd[2] + a * ax.right[2] + b * ax.down[2];
      const double len = std::sqrt(dx * dx + dy * dy);
      Colour c = ceiling;
      if (len < 1e-9) {
        c = dz < 0 ? floorColour(pose.x_m, pose.y_m) : ceiling;
      } else {
        const double s = dz / len;  // rise per metre of horizontal travel
        const double floor_rho = s < 0 ? -H / s : kInfinity;
        const double ceil_rho = s > 0 ? (ceil_h - H) / s : kInfinity;
        const double rel = wrapPi(std::atan2(dy, dx) - heading);
        const int bi =
            std::clamp(static_cast<int>(std::lround((rel - rel_min_rad_) * inv_bin)), 0, bins_ - 1);
        const Hit* slots = &hits_[static_cast<std::size_t>(bi) * kMaxHits];
        const int n = hit_count_[static_cast<std::size_t>(bi)];
        bool done = false;
        for (int j = 0; j < n && !done; ++j) {
          const Hit& h = slots[j];
          if (floor_rho < h.rho_in_m || ceil_rho < h.rho_in_m) break;
          const Prim& p = prims_[static_cast<std::size_t>(h.prim)];
          const double zi = H + s * h.rho_in_m, zo = H + s * h.rho_out_m;
          if (zi >= p.z0_m && zi <= p.z1_m) {
            c = {p.side.b * h.shade, p.side.g * h.shade, p.side.r * h.shade};
            done = true;
          } else if (zi > p.z1_m && zo <= p.z1_m) {
            c = p.top, done = true;  // looking down onto the top face
          } else if (zi < p.z0_m && zo >= p.z0_m) {
            c = p.bottom, done = true;  // looking up at the underside (desk tops)
          }
        }
        if (!done) {
          if (s < 0 && floor_rho < kInfinity) {
            c = floorColour(pose.x_m + floor_rho * dx / len, pose.y_m + floor_rho * dy / len);
          } else {
            c = ceiling;
          }
        }
      }
      row[3 * u] = c.b, row[3 * u + 1] = c.g, row[3 * u + 2] = c.r;
    }
  }
}

const cv::Mat& Renderer::renderRows(const RobotPose& pose_in, int v_min, int v_max, const Effects& effects,
                                    Rng& rng) {
  const RobotPose pose = withHeight(pose_in, cam_);
  v_min = std::clamp(v_min, 0, cam_.intr.height - 1);
  v_max = std::clamp(v_max, v_min, cam_.intr.height - 1);
  out_.setTo(cv::Scalar::all(0));
  castBins(pose, v_min, v_max);
  shadeRows(pose, v_min, v_max);
  applyEffects(v_min, v_max, effects, rng);
  return out_;
}

const cv::Mat& Renderer::render(const RobotPose& pose, const Effects& effects, Rng& rng) {
  return renderRows(pose, 0, cam_.intr.height - 1, effects, rng);
}

cv::Mat render(const World& world, const CameraModel& cam, const RobotPose& pose, const Effects& effects,
               Rng& rng, const std::vector<Occluder>& occluders) {
  Renderer r(world, cam, static_cast<int>(occluders.size()));
  r.setOccluders(occluders);
  return r.render(pose, effects, rng).clone();
}

}  // namespace natlm::sim
