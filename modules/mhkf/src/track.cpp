#include "natlm/mhkf/track.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>

#include "natlm/core/angles.hpp"
#include "natlm/mhkf/feature_model.hpp"

namespace natlm::mhkf {

void writePoseLine(std::ostream& out, double t_s, int robot, const Mhkf& filter) {
  const Hypothesis& b = filter.best();
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "{\"t_s\": %.10g, \"robot\": %d, \"x\": %.4f, \"y\": %.4f, \"heading_deg\": %.3f, \"hypotheses\": %d, "
                "\"weight\": %.4f}\n",
                t_s, robot, b.mean.x(), b.mean.y(), b.headingDeg(), filter.size(), b.weight);
  out << buf;
}

bool onCorrectHalf(double x_est, double y_est, double heading_est_deg, double x_true, double y_true,
                   double heading_true_deg) {
  return angularDistance(heading_est_deg, heading_true_deg) < 90.0 &&
         std::hypot(x_est - x_true, y_est - y_true) <= std::hypot(x_est + x_true, y_est + y_true);
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (pos - static_cast<double>(i)) * (v[j] - v[i]);
}

namespace {
struct RobotState {
  explicit RobotState(const MhkfParams& p) : filter(p) {}
  Mhkf filter;
  std::vector<std::size_t> obs;  // indices into in.observations, by time
  std::size_t next_obs = 0;
  std::vector<FieldFeature> features;
  std::uint32_t output_id = 0;
};
}  // namespace

TrackSummary runTrack(const TrackInput& in, const MhkfParams& params, HeadingSource* heading,
                      std::ostream& out) {
  TrackSummary sum;
  std::map<int, std::unique_ptr<RobotState>> robots;
  auto stateOf = [&](int robot) -> RobotState& {
    auto& s = robots[robot];
    if (!s) {
      s = std::make_unique<RobotState>(params);
      s->features.reserve(kMaxFeaturesPerUpdate);
    }
    return *s;
  };
  for (std::size_t i = 0; i < in.observations.size(); ++i) stateOf(in.observations[i].robot).obs.push_back(i);
  for (auto& [id, s] : robots)
    std::stable_sort(s->obs.begin(), s->obs.end(), [&](std::size_t a, std::size_t b) {
      return in.observations[a].t_s < in.observations[b].t_s;
    });
  HeadingLikelihood h;
  h.p.reserve(3600);
  for (std::size_t r = 0; r < in.rows.size(); ++r) {
    const TrackRow& row = in.rows[r];
    RobotState& s = stateOf(row.robot);
    const auto stamp_us = static_cast<std::int64_t>(std::llround(row.t_s * 1e6));
    s.filter.predict({row.odom_dx_m, row.odom_dy_m, row.odom_dtheta_deg}, stamp_us);
    // The heading first: a filter waiting to seed then seeds from features AND heading modes.
    if (heading && params.use_heading && heading->headingFor(r, row, stamp_us, h)) {
      h.player = static_cast<std::uint8_t>(row.robot);
      h.camera_yaw_deg = static_cast<float>(row.head_yaw_deg);
      s.filter.updateHeading(h);
      ++sum.heading_updates;
    }
    // Features seen up to this row's time (and after the previous row's).
    s.features.clear();
    while (s.next_obs < s.obs.size() && in.observations[s.obs[s.next_obs]].t_s <= row.t_s + 1e-6) {
      const TrackObservation& o = in.observations[s.obs[s.next_obs++]];
      if (s.features.size() < kMaxFeaturesPerUpdate) s.features.push_back(o.feature);
    }
    if (!s.features.empty()) {
      s.filter.updateFeatures(s.features);
      ++sum.feature_updates;
    }
    writePoseLine(out, row.t_s, row.robot, s.filter);
    ++sum.rows;
    const Hypothesis& b = s.filter.best();
    sum.estimates.push_back({row.t_s, row.robot, b.mean.x(), b.mean.y(), b.headingDeg()});
    if (b.id != s.output_id) {
      s.output_id = b.id;
      sum.switches.push_back(
          {row.t_s, row.robot, b.origin, b.origin_nats, b.mean.x(), b.mean.y(), b.headingDeg()});
    }
    if (row.x_m && row.y_m && row.heading_deg) {
      ++sum.with_truth;
      sum.position_error_m.push_back(std::hypot(b.mean.x() - *row.x_m, b.mean.y() - *row.y_m));
      sum.heading_error_deg.push_back(angularDistance(b.headingDeg(), *row.heading_deg));
      if (onCorrectHalf(b.mean.x(), b.mean.y(), b.headingDeg(), *row.x_m, *row.y_m, *row.heading_deg)) ++sum.correct_half;
    }
  }
  for (const auto& [id, s] : robots) {
    const Diagnostics& d = s->filter.diagnostics();
    sum.rejected_inputs += d.rejected_inputs;
    sum.stale_headings += d.stale_headings;
    sum.reseeds += d.reseeds;
    sum.twins += d.twin_challenges;
    sum.heading_reseeds += d.heading_reseeds;
    sum.feature_reseeds += d.feature_reseeds;
  }
  return sum;
}

}  // namespace natlm::mhkf
