// team_summary: what this robot tells its teammates. Takes the filter's PoseHypotheses and the
// latest HeadingLikelihood, compacts them (best hypothesis, its covariance as standard deviations
// and a correlation, the heading as up to 3 von Mises modes) and offers the result to the budget
// limiter every tick; what the limiter lets through is published on natlm/team/summary (a 48-byte
// payload: modules/team/include/natlm/team/team_summary_codec.hpp).
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "natlm/core/config.hpp"
#include "natlm/team/budget_limiter.hpp"
#include "natlm/team/von_mises.hpp"
#include "natlm/interfaces/plugin.hpp"

namespace natlm::team {

class TeamSummaryModule final : public Module {
 public:
  explicit TeamSummaryModule(const Config& c)
      : team_(static_cast<std::uint8_t>(c.integer("team", 0, 255))),
        player_(static_cast<std::uint8_t>(c.integer("player", 1, 7))),
        stale_us_(static_cast<std::int64_t>(c.number("stale_ms", 1.0, 60000.0) * 1000.0)),
        limiter_(team::BudgetParams::fromConfig(c.section("budget"))) {
    info_ = ModuleInfo{"team_summary", "0.1.0",
                       {port<PoseHypotheses>("natlm/pose", "the filter's hypotheses"),
                        port<HeadingLikelihood>("natlm/heading", "this robot's heading likelihood")},
                       {port<TeamSummary>("natlm/team/summary", "budget-limited summary for teammates")},
                       {{"team", "", 0, 255, "team number"},
                        {"player", "", 1, 7, "player number"},
                        {"stale_ms", "ms", 1, 60000, "inputs older than this are not summarised"},
                        {"budget.*", "", 0, 0, "budget limiter (config/dds/team.yml)"}}};
  }
  [[nodiscard]] const ModuleInfo& info() const override { return info_; }
  void connect(Bus& bus) override {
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
  void tick(Bus& bus, std::int64_t now_us) override {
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

 private:
  ModuleInfo info_;
  std::uint8_t team_, player_;
  std::int64_t stale_us_;
  team::BudgetLimiter limiter_;
  TeamSummary s_{};
  std::int64_t start_us_ = 0, pose_us_ = 0, heading_us_ = 0;
};

}  // namespace natlm::team

NATLM_REGISTER_MODULE(natlm::team::TeamSummaryModule, "team_summary", "0.1.0");
