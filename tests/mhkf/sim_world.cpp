#include "sim_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "natlm/core/angles.hpp"

namespace natlm::mhkf::testing {

double Rng::gaussian() {
  const double u1 = 1.0 - uniform(), u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void observe(const FieldLandmarks& lm, double x, double y, double th_deg, const SimConfig& cfg, Rng& rng, double t_s,
             int robot, std::vector<SimObs>& out) {
  for (int k = 0; k < kFeatureKinds; ++k) {
    const auto kind = static_cast<FeatureKind>(k);
    for (int i = 0; i < lm.count(kind); ++i) {
      const LandmarkPosition& l = lm.at(kind, i);
      const double r = std::hypot(l.x_m - x, l.y_m - y);
      const double b = wrap180(std::atan2(l.y_m - y, l.x_m - x) * kDegPerRad - th_deg);
      if (r < 0.3 || r > cfg.max_range_m || std::fabs(b) > cfg.fov_half_deg) continue;
      if (rng.uniform() > cfg.detect_prob) continue;
      const double sr = 0.03 + 0.04 * r, sb = 2.0;
      out.push_back({t_s, robot, kind, std::max(0.05, r + sr * rng.gaussian()), b + sb * rng.gaussian(), sr, sb});
    }
  }
}

SimSequence simulate(const SimConfig& cfg, const FieldLandmarks& lm, const SurroundDistance& surround) {
  SimSequence seq;
  Rng rng(cfg.seed);
  struct Robot {
    double x, y, th, tx, ty;
  };
  std::vector<Robot> robots;
  auto waypoint = [&](Robot& r) {
    r.tx = -4.0 + 8.0 * rng.uniform();
    r.ty = -2.6 + 5.2 * rng.uniform();
  };
  for (int i = 0; i < cfg.robots; ++i) {
    Robot r{-4.0 + 8.0 * rng.uniform(), -2.5 + 5.0 * rng.uniform(), 360.0 * rng.uniform(), 0.0, 0.0};
    waypoint(r);
    robots.push_back(r);
  }
  const double dt = 1.0 / cfg.rate_hz;
  const int steps = static_cast<int>(std::lround(cfg.duration_s * cfg.rate_hz));
  bool kidnapped = false;
  for (int s = 0; s <= steps; ++s) {
    const double t = s * dt;
    for (int i = 0; i < cfg.robots; ++i) {
      Robot& r = robots[static_cast<std::size_t>(i)];
      double mdx = 0.0, mdth = 0.0;
      if (s > 0) {
        if (std::hypot(r.tx - r.x, r.ty - r.y) < 0.3) waypoint(r);
        const double want = wrap180(std::atan2(r.ty - r.y, r.tx - r.x) * kDegPerRad - r.th);
        mdth = std::clamp(want, -cfg.turn_deg_per_s * dt, cfg.turn_deg_per_s * dt);
        mdx = std::fabs(want) < 45.0 ? cfg.speed_m_per_s * dt : 0.02 * dt;
        r.th = wrap360(r.th + mdth);
        r.x += mdx * std::cos(r.th * kRadPerDeg);
        r.y += mdx * std::sin(r.th * kRadPerDeg);
      }
      if (i == 1 && !kidnapped && cfg.kidnap_at_s >= 0.0 && t >= cfg.kidnap_at_s) {
        // Picked up and put down elsewhere: odometry does not know.
        kidnapped = true;
        r.x = -r.x * 0.5 + 1.0;
        r.y = -r.y;
        r.th = wrap360(r.th + 150.0);
        waypoint(r);
      }
      SimRow row;
      row.t_s = t;
      row.robot = i + 1;
      row.odx = mdx * (1.0 + cfg.odom_noise_frac * rng.gaussian());
      row.ody = 0.005 * rng.gaussian() * (mdx > 0.0 ? 1.0 : 0.0);
      row.odth_deg = mdth * (1.0 + cfg.odom_noise_frac * rng.gaussian());
      row.x = r.x;
      row.y = r.y;
      row.th_deg = r.th;
      row.centre_deg = surround.centreHeadingDeg(r.x, r.y, r.th * kRadPerDeg);
      seq.rows.push_back(row);
      observe(lm, r.x, r.y, r.th, cfg, rng, t, i + 1, seq.obs);
      if (rng.uniform() < cfg.false_prob)
        seq.obs.push_back({t, i + 1, static_cast<FeatureKind>(static_cast<int>(rng.uniform() * kFeatureKinds)),
                           0.5 + 4.5 * rng.uniform(), cfg.fov_half_deg * (2.0 * rng.uniform() - 1.0), 0.2, 2.0});
    }
  }
  return seq;
}

void writeDataset(const SimSequence& seq, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream y(dir + "/dataset.yml");
  y << "%YAML:1.0\n---\nname: \"mhkf-test\"\ncamera:\n   width: 320\n   height: 240\n   fx: 299.0\n   fy: 299.0\n"
       "   cx: 159.5\n   cy: 119.5\n   height_m: 0.50\nsequence: \"sequence.csv\"\nobservations: \"observations.csv\"\n"
       "field:\n   length_m: 9.00\n   width_m: 6.00\n";
  std::ofstream s(dir + "/sequence.csv");
  s << "t_s,robot,image,u0,v0,u1,v1,odom_dx_m,odom_dy_m,odom_dtheta_deg,x,y,heading_deg,centre_heading_deg\n";
  char buf[256];
  for (const SimRow& r : seq.rows) {
    std::snprintf(buf, sizeof buf, "%.3f,%d,,,,,,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", r.t_s, r.robot, r.odx, r.ody,
                  r.odth_deg, r.x, r.y, r.th_deg, r.centre_deg);
    s << buf;
  }
  std::ofstream o(dir + "/observations.csv");
  o << "t_s,robot,kind,range_m,bearing_deg,range_sigma_m,bearing_sigma_deg\n";
  for (const SimObs& b : seq.obs) {
    std::snprintf(buf, sizeof buf, "%.3f,%d,%s,%.6f,%.6f,%.6f,%.6f\n", b.t_s, b.robot,
                  std::string(featureKindName(b.kind)).c_str(), b.range_m, b.bearing_deg, b.range_sigma_m,
                  b.bearing_sigma_deg);
    o << buf;
  }
}

}  // namespace natlm::mhkf::testing
