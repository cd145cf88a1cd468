// Robot motion and odometry of the match simulation.
#include "natlm/sim/match.hpp"

#include <algorithm>
#include <cmath>

#include "natlm/core/angles.hpp"
#include "natlm/sim/dataset_writer.hpp"
#include "natlm/sim/ground_truth.hpp"
#include "match_detail.hpp"

namespace natlm::sim {
namespace {

struct RobotState {
  double x = 0, y = 0, th_deg = 0;  // truth
  double wx = 0, wy = 0;            // current waypoint
  double pause_s = 0;               // standing still (looking around, waiting for the ball)
  double scale_bias = 0, drift_deg_per_m = 0;  // this robot's systematic odometry errors
  double phase = 0;                 // gait phase for the camera sway, radians
  double scan_phase = 0;            // phase of the head's scan, radians
};

void newWaypoint(RobotState& r, const FieldSpec& f, Rng& rng) {
  r.wx = rng.uniform(-f.length_m / 2 + 0.2, f.length_m / 2 - 0.2);
  r.wy = rng.uniform(-f.width_m / 2 + 0.2, f.width_m / 2 - 0.2);
}

}  // namespace

MatchResult simulateMatch(const World& world, const SimParams& params, int robots, double seconds,
                          std::uint64_t seed) {
  const MatchParams& mp = params.match;
  const FieldSpec& f = world.field;
  const double dt = 1.0 / mp.rate_hz;
  const auto steps = static_cast<std::size_t>(std::llround(seconds * mp.rate_hz));
  const StaticWorld truth(world);
  const std::vector<FieldFeature> features = fieldFeatures(f);
  Rng rng(subSeed(seed, 7777));
  Rng scan_rng(subSeed(seed, 7778));  // (its own draws: a straight head leaves the rest unchanged)
  std::vector<RobotState> st(static_cast<std::size_t>(robots));
  for (RobotState& r : st) {
    // Kick-off-like start: anywhere on the field, facing roughly along the field.
    r.x = rng.uniform(-f.length_m / 2 + 0.3, f.length_m / 2 - 0.3);
    r.y = rng.uniform(-f.width_m / 2 + 0.3, f.width_m / 2 - 0.3);
    r.th_deg = wrap360(rng.uniform(0.0, 360.0));
    newWaypoint(r, f, rng);
    r.scale_bias = rng.truncatedNormal(mp.odom_scale_sigma, 3 * mp.odom_scale_sigma);
    r.drift_deg_per_m = rng.truncatedNormal(mp.odom_drift_deg_per_m, 3 * mp.odom_drift_deg_per_m);
    r.phase = rng.uniform(0.0, 2 * std::numbers::pi);
    r.scan_phase = scan_rng.uniform(0.0, 2 * std::numbers::pi);
  }
  MatchResult res;
  res.rows.reserve(steps * st.size());
  std::vector<RobotPose> cams(st.size());
  std::vector<double> yaws(st.size(), 0.0);
  for (std::size_t k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    for (std::size_t i = 0; i < st.size(); ++i) {
      RobotState& r = st[i];
      SequenceRecord row;
      row.t_s = t;
      row.robot = static_cast<int>(i) + 1;
      double speed = 0.0;
      if (k > 0) {
        const double x0 = r.x, y0 = r.y, th0 = r.th_deg;
        // Walk: turn towards the waypoint (rate-limited), forward speed falling off with the turn.
        if (r.pause_s > 0) {
          r.pause_s -= dt;
        } else {
          const double want = std::atan2(r.wy - r.y, r.wx - r.x) * kDegPerRad;
          const double err = wrap180(want - r.th_deg);
          const double turn = std::clamp(err, -mp.turn_rate_max_dps * dt, mp.turn_rate_max_dps * dt);
          speed = mp.walk_speed_max_mps * std::max(0.0, std::cos(err * kRadPerDeg));
          r.th_deg = wrap360(r.th_deg + turn);
          r.x += speed * dt * std::cos(r.th_deg * kRadPerDeg);
          r.y += speed * dt * std::sin(r.th_deg * kRadPerDeg);
          if (std::hypot(r.wx - r.x, r.wy - r.y) < 0.15) {
            newWaypoint(r, f, rng);
            if (rng.chance(0.4)) r.pause_s = rng.uniform(0.5, 4.0);
          }
        }
        // True motion in the previous robot frame, and what odometry makes of it.
        const double c = std::cos(th0 * kRadPerDeg), s = std::sin(th0 * kRadPerDeg);
        const double gx = r.x - x0, gy = r.y - y0;
        const double dx = c * gx + s * gy, dy = -s * gx + c * gy, dth = wrap180(r.th_deg - th0);
        const double d = std::hypot(dx, dy);
        row.odom_dx_m = dx * (1 + r.scale_bias) + mp.odom_trans_noise * d * rng.normal();
        row.odom_dy_m = dy * (1 + r.scale_bias) + mp.odom_trans_noise * d * rng.normal();
        row.odom_dtheta_deg = dth + r.drift_deg_per_m * d + mp.odom_rot_noise * std::fabs(dth) * rng.normal() +
                              mp.odom_rot_per_m_deg * std::sqrt(d) * rng.normal();
        // Unodometered disturbances: a slip, or the referee's pick-up (placed anywhere, any heading).
        if (rng.chance(mp.slip_rate_per_min / 60.0 * dt)) {
          r.x += mp.slip_size_m * rng.normal(), r.y += mp.slip_size_m * rng.normal();
          r.th_deg = wrap360(r.th_deg + mp.slip_turn_deg * rng.normal());
        }
        if (rng.chance(mp.kidnap_rate_per_min / 60.0 * dt)) {
          r.x = rng.uniform(-f.length_m / 2, f.length_m / 2);
          r.y = rng.uniform(-f.width_m / 2, f.width_m / 2);
          r.th_deg = rng.uniform(0.0, 360.0);
          newWaypoint(r, f, rng);
          row.kidnapped = true;
          ++res.kidnaps;
        }
        const double lim_x = f.length_m / 2 + f.border_m - 0.2, lim_y = f.width_m / 2 + f.border_m - 0.2;
        r.x = std::clamp(r.x, -lim_x, lim_x), r.y = std::clamp(r.y, -lim_y, lim_y);
      }
      // Camera: head pitch plus walking sway at about two steps per second; the head scans from side
      // to side (a sine of head_scan_deg amplitude).
      const double walk = speed / mp.walk_speed_max_mps;
      r.phase += 2 * std::numbers::pi * 2.0 * dt;
      const double yaw =
          mp.head_scan_deg * std::sin(2 * std::numbers::pi * t / mp.head_scan_period_s + r.scan_phase);
      RobotPose cam;
      cam.x_m = r.x, cam.y_m = r.y, cam.heading_deg = wrap360(r.th_deg + yaw);
      cam.pitch_deg = mp.head_pitch_deg + walk * mp.sway_pitch_deg * std::sin(2 * r.phase) + 0.3 * rng.normal();
      cam.roll_deg = walk * mp.sway_roll_deg * std::sin(r.phase) + 0.3 * rng.normal();
      cam.height_m = params.camera.intr.height_m + 0.005 * walk * std::sin(2 * r.phase);
      row.camera = cam;
      row.head_yaw_deg = yaw;
      row.x_m = r.x, row.y_m = r.y, row.heading_deg = r.th_deg;
      row.centre_heading_deg = truth.centreHeading(cam);
      cams[i] = cam;
      yaws[i] = yaw;
      res.rows.push_back(row);
    }
    for (std::size_t i = 0; i < st.size(); ++i)
      detail::observe(features, cams, yaws[i], i, static_cast<double>(k) * dt, params, rng, res.observations);
  }
  return res;
}

}  // namespace natlm::sim
