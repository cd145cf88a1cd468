// Field features and the detector model of the match simulation: what the framework's vision
// reports, symmetric by nature (dataset-format.md, "Sequences").
#include <algorithm>
#include <cmath>

#include "match_detail.hpp"
#include "natlm/core/angles.hpp"

namespace natlm::sim {

std::vector<FieldFeature> fieldFeatures(const FieldSpec& f) {
  const double hx = f.length_m / 2, hy = f.width_m / 2;
  std::vector<FieldFeature> out;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      out.push_back({"goalpost", sx * hx, sy * f.goal_width_m / 2});
      out.push_back({"corner", sx * hx, sy * hy});                                                   // field
      out.push_back({"corner", sx * (hx - f.penalty_area_length_m), sy * f.penalty_area_width_m / 2});  // penalty area
      out.push_back({"corner", sx * (hx - f.goal_area_length_m), sy * f.goal_area_width_m / 2});        // goal area
      out.push_back({"t_junction", sx * hx, sy * f.penalty_area_width_m / 2});
      out.push_back({"t_junction", sx * hx, sy * f.goal_area_width_m / 2});
    }
    out.push_back({"penalty_spot", sx * (hx - f.penalty_mark_distance_m), 0.0});
    out.push_back({"t_junction", 0.0, sx * hy});  // halfway line meets the touch line
  }
  out.push_back({"centre_circle", 0.0, 0.0});
  return out;
}

namespace detail {
namespace {
const char* const kKinds[] = {"goalpost", "centre_circle", "penalty_spot", "corner", "t_junction"};
}

void observe(const std::vector<FieldFeature>& features, const std::vector<RobotPose>& cams,
             double head_yaw_deg, std::size_t self, double t_s, const SimParams& params, Rng& rng,
             std::vector<FeatureObservation>& out) {
  const MatchParams& mp = params.match;
  const RobotPose& me = cams[self];
  const CameraIntrinsics& k = params.camera.intr;
  const double half_h = std::atan((k.width / 2.0) / k.fx) * kDegPerRad - 2.0;
  const double half_v = std::atan((k.height / 2.0) / k.fy) * kDegPerRad;
  auto report = [&](const std::string& kind, double range, double bearing, bool fp) {
    FeatureObservation o;
    o.t_s = t_s, o.robot = static_cast<int>(self) + 1, o.kind = kind, o.false_positive = fp;
    o.range_sigma_m = std::max(mp.range_sigma_min_m, mp.range_sigma_frac * range);
    o.bearing_sigma_deg = mp.bearing_sigma_deg;
    o.range_m = std::max(0.05, range + o.range_sigma_m * rng.normal());
    // (seen in the camera's view; reported against the body)
    o.bearing_deg = wrap180(bearing + head_yaw_deg + o.bearing_sigma_deg * rng.normal());
    out.push_back(o);
  };
  const double c = std::cos(me.heading_deg * kRadPerDeg), s = std::sin(me.heading_deg * kRadPerDeg);
  for (const FieldFeature& f : features) {
    const double gx = f.x_m - me.x_m, gy = f.y_m - me.y_m;
    const double lx = c * gx + s * gy, ly = -s * gx + c * gy;
    const double range = std::hypot(lx, ly);
    const double bearing = std::atan2(ly, lx) * kDegPerRad;
    const bool post = f.kind == "goalpost";
    if (range < 0.3 || range > (post ? mp.post_range_max_m : mp.feature_range_max_m)) continue;
    if (std::fabs(bearing) > half_h) continue;
    // Floor features must be inside the vertical view: depression below the horizon vs the pitch.
    // Posts are tall; their foot may leave the image while the post is still seen.
    const double depression = std::atan2(me.height_m, range) * kDegPerRad;
    if (!post && std::fabs(depression - me.pitch_deg) > half_v) continue;
    // Hidden behind another robot (a 0.15 m radius) that is closer on nearly the same bearing.
    bool hidden = false;
    for (std::size_t j = 0; j < cams.size() && !hidden; ++j) {
      if (j == self) continue;
      const double ox = c * (cams[j].x_m - me.x_m) + s * (cams[j].y_m - me.y_m);
      const double oy = -s * (cams[j].x_m - me.x_m) + c * (cams[j].y_m - me.y_m);
      const double orange = std::hypot(ox, oy);
      if (orange < range && orange > 0.05 &&
          angularDistance(std::atan2(oy, ox) * kDegPerRad, bearing) < std::atan2(0.15, orange) * kDegPerRad)
        hidden = true;
    }
    if (hidden || !rng.chance(mp.detect_probability)) continue;
    report(f.kind, range, bearing, false);
  }
  // False positives: a Poisson count (rate per frame), anywhere in view, any kind.
  double budget = rng.uniform();
  double p = std::exp(-mp.false_positive_rate), cdf = p;
  for (int n = 0; budget > cdf && n < 8; ++n) {
    report(kKinds[rng.integer(0, 4)], rng.uniform(0.5, 4.0), rng.uniform(-half_h, half_h), true);
    p *= mp.false_positive_rate / (n + 1);
    cdf += p;
  }
}

}  // namespace detail
}  // namespace natlm::sim
