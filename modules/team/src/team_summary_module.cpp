// The team_summary module (team_summary_module.hpp).
#include "natlm/team/team_summary_module.hpp"

#include <algorithm>
#include <cmath>

#include "natlm/core/config.hpp"
#include "natlm/interfaces/plugin.hpp"
#include "natlm/team/von_mises.hpp"

namespace natlm::team {

TeamSummaryModule::TeamSummaryModule(const Config& c, const RobotIdentity& robot)
    : team_(robot.team),
      player_(robot.player),
      stale_us_(static_cast<std::int64_t>(c.number("stale_ms", 1.0, 60000.0) * 1000.0)),
      limiter_(BudgetParams::fromConfig(c.section("budget"))) {}

void TeamSummaryModule::connect(Bus& bus) {
  bus.subscribe<PoseHypotheses>("natlm/pose", [this](const PoseHypotheses& p) {
    if (p.n == 0) return;
    const auto* best = std::max_element(p.hypotheses.begin(), p.hypotheses.begin() + p.n,
                                        [](const auto& a, const auto& b) { return a.weight < b.weight; });
    s_.x_m = best->x_m;
    s_.y_m = best->y_m;
    s_.theta_deg = best->theta_deg;
    s_.std_x_m = std::sqrt(best->cov[0]);
    s_.std_y_m = std::sqrt(best->cov[3]);
    const float sxy = s_.std_x_m * s_.std_y_m;
    s_.corr_xy = sxy > 0.0f ? std::clamp(best->cov[1] / sxy, -1.0f, 1.0f) : 0.0f;
    s_.std_theta_deg = std::sqrt(best->cov[5]);
    pose_us_ = p.stamp_us;
  });
  bus.subscribe<HeadingLikelihood>("natlm/heading", [this](const HeadingLikelihood& h) {
    s_.heading_confidence = h.confidence;
    s_.camera_yaw_deg = h.camera_yaw_deg;  // (the modes are the camera's centre-heading)
    s_.n_modes = team::fitVonMises(h.p, s_.modes);
    heading_us_ = h.stamp_us;
  });
}
void TeamSummaryModule::tick(Bus& bus, std::int64_t now_us) {
  if (start_us_ == 0) start_us_ = now_us;
  s_.team = team_;
  s_.player = player_;
  s_.stamp_us = now_us;
  s_.flags = 0;
  if (pose_us_ > 0 && now_us - pose_us_ <= stale_us_) s_.flags |= TeamSummary::kPoseValid;
  if (heading_us_ > 0 && now_us - heading_us_ <= stale_us_) s_.flags |= TeamSummary::kHeadingValid;
  if (!limiter_.offer(s_, static_cast<double>(now_us - start_us_) * 1e-6)) return;
  bus.publish("natlm/team/summary", s_);
  ++s_.sequence;
}

}  // namespace natlm::team

NATLM_REGISTER_MODULE(natlm::team::TeamSummaryModule, natlm::team::kTeamSummaryModule);
