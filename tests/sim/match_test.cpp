// Match sequences: odometry integrates to truth, kidnaps jump, observations match the field.
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "natlm/core/angles.hpp"
#include "natlm/sim/match.hpp"
#include "sim_fixtures.hpp"

namespace natlm::sim {
namespace {

SimParams quietParams() {
  SimParams p = test::smallParams();
  MatchParams& m = p.match;
  m.kidnap_rate_per_min = 0, m.slip_rate_per_min = 0;
  m.odom_scale_sigma = 0, m.odom_drift_deg_per_m = 0, m.odom_trans_noise = 0, m.odom_rot_noise = 0;
  m.odom_rot_per_m_deg = 0;
  return p;
}

struct Pose2 {
  double x, y, th_deg;
};

// Composes odometry steps (robot frame of the previous pose) from the first true pose.
std::map<int, Pose2> integrate(const MatchResult& m, std::map<int, double>* worst = nullptr) {
  std::map<int, Pose2> est;
  for (const SequenceRecord& r : m.rows) {
    auto it = est.find(r.robot);
    if (it == est.end()) {
      est[r.robot] = {r.x_m, r.y_m, r.heading_deg};
      continue;
    }
    Pose2& e = it->second;
    const double c = std::cos(e.th_deg * kRadPerDeg), s = std::sin(e.th_deg * kRadPerDeg);
    e.x += c * r.odom_dx_m - s * r.odom_dy_m;
    e.y += s * r.odom_dx_m + c * r.odom_dy_m;
    e.th_deg = wrap360(e.th_deg + r.odom_dtheta_deg);
    if (worst) (*worst)[r.robot] = std::max((*worst)[r.robot], std::hypot(e.x - r.x_m, e.y - r.y_m));
  }
  return est;
}

TEST(SimMatch, NoiseFreeOdometryIntegratesToTruth) {
  const MatchResult m = simulateMatch(test::emptyRoom(), quietParams(), 3, 20.0, 5);
  ASSERT_EQ(m.rows.size(), 3u * 600u);
  EXPECT_EQ(m.kidnaps, 0);
  std::map<int, double> worst;
  integrate(m, &worst);
  for (const auto& [robot, err] : worst) EXPECT_LT(err, 1e-6) << "robot " << robot;
}

TEST(SimMatch, NoisyOdometryDriftsButStaysPlausible) {
  SimParams p = quietParams();
  p.match.odom_scale_sigma = 0.05, p.match.odom_trans_noise = 0.05, p.match.odom_drift_deg_per_m = 3.0;
  p.match.odom_rot_per_m_deg = 2.0, p.match.odom_rot_noise = 0.05;
  const MatchResult m = simulateMatch(test::emptyRoom(), p, 3, 20.0, 5);
  std::map<int, double> worst;
  integrate(m, &worst);
  // At most 0.3 m/s * 20 s = 6 m walked: 3-sigma scale 15% (0.9 m) plus heading drift of a few
  // degrees a metre bounds the error well under 3 m; and some error there must be.
  double total = 0;
  for (const auto& [robot, err] : worst) {
    EXPECT_LT(err, 3.0) << "robot " << robot;
    total += err;
  }
  EXPECT_GT(total, 0.01);
}

TEST(SimMatch, WalkingIsPlausible) {
  const SimParams p = quietParams();
  const MatchResult m = simulateMatch(test::emptyRoom(), p, 2, 30.0, 9);
  const double dt = 1.0 / p.match.rate_hz;
  for (const SequenceRecord& r : m.rows) {
    EXPECT_LE(std::hypot(r.odom_dx_m, r.odom_dy_m), p.match.walk_speed_max_mps * dt + 1e-9);
    EXPECT_LE(std::fabs(r.odom_dtheta_deg), p.match.turn_rate_max_dps * dt + 1e-9);
    EXPECT_LE(std::fabs(r.x_m), 4.5 + 0.7);
  }
}

TEST(SimMatch, KidnapMovesTruthNotOdometry) {
  SimParams p = quietParams();
  p.match.kidnap_rate_per_min = 30.0;  // about every 2 s
  const MatchResult m = simulateMatch(test::emptyRoom(), p, 1, 20.0, 3);
  EXPECT_GT(m.kidnaps, 3);
  int big_jumps = 0;
  for (std::size_t i = 1; i < m.rows.size(); ++i) {
    const SequenceRecord &a = m.rows[i - 1], &b = m.rows[i];
    if (!b.kidnapped) continue;
    EXPECT_LE(std::hypot(b.odom_dx_m, b.odom_dy_m), 0.3 / 30.0 + 1e-9);  // odometry saw one step
    big_jumps += std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) > 0.5 ? 1 : 0;
  }
  EXPECT_GE(big_jumps, m.kidnaps / 2);
}

// With the head straight and scanning: observations are seen in the camera's view and reported in
// the body's frame, so composed with the body's pose they land on field features.
TEST(SimMatch, NoiseFreeObservationsLieOnFieldFeatures) {
  for (const double scan : {0.0, 45.0}) {
    SimParams p = quietParams();
    MatchParams& mp = p.match;
    mp.range_sigma_frac = 0, mp.range_sigma_min_m = 0, mp.bearing_sigma_deg = 0, mp.false_positive_rate = 0;
    mp.detect_probability = 1.0;
    mp.head_scan_deg = scan;
    const World w = test::emptyRoom();
    const MatchResult m = simulateMatch(w, p, 2, 10.0, 4);
    const std::vector<FieldFeature> feats = fieldFeatures(w.field);
    EXPECT_EQ(feats.size(), 4u + 1u + 2u + 12u + 10u);  // posts, circle, spots, L, T
    ASSERT_GT(m.observations.size(), 50u);
    // Rows are time-major with robots 1..R: index = step * R + robot - 1.
    for (const FeatureObservation& o : m.observations) {
      const auto step = static_cast<std::size_t>(std::llround(o.t_s * mp.rate_hz));
      const SequenceRecord& r = m.rows[step * 2 + static_cast<std::size_t>(o.robot - 1)];
      const double b = (r.heading_deg + o.bearing_deg) * kRadPerDeg;
      const double fx = r.x_m + o.range_m * std::cos(b), fy = r.y_m + o.range_m * std::sin(b);
      double best = 1e9;
      for (const FieldFeature& f : feats)
        if (f.kind == o.kind) best = std::min(best, std::hypot(f.x_m - fx, f.y_m - fy));
      EXPECT_LT(best, 1e-3) << o.kind << " at t " << o.t_s << " scan " << scan;
      EXPECT_LE(std::fabs(wrap180(o.bearing_deg - r.head_yaw_deg)),
                p.camera.hfovDeg() / 2);  // in the camera's view
    }
  }
}

// The head scans from side to side: the camera turns, the body (truth heading, odometry) does not.
TEST(SimMatch, AScanningHeadTurnsTheCameraNotTheBody) {
  SimParams p = quietParams();
  p.match.head_scan_deg = 45.0;
  p.match.head_scan_period_s = 4.0;
  const MatchResult m = simulateMatch(test::emptyRoom(), p, 2, 8.0, 5);
  double lo = 0.0, hi = 0.0;
  for (const SequenceRecord& r : m.rows) {
    EXPECT_LE(std::fabs(r.head_yaw_deg), 45.0 + 1e-9);
    EXPECT_NEAR(wrap180(r.camera.heading_deg - r.heading_deg - r.head_yaw_deg), 0.0, 1e-9);
    if (r.robot == 1) lo = std::min(lo, r.head_yaw_deg), hi = std::max(hi, r.head_yaw_deg);
  }
  EXPECT_LT(lo, -40.0);  // two scans in 8 s reach both sides
  EXPECT_GT(hi, 40.0);
  std::map<int, double> worst;
  integrate(m, &worst);  // noise-free odometry follows the body
  for (const auto& [robot, err] : worst) EXPECT_LT(err, 1e-6) << "robot " << robot;
}

}  // namespace
}  // namespace natlm::sim
