// Budget limiter (budget_limiter.hpp).
#include "natlm/team/budget_limiter.hpp"

#include <algorithm>
#include <cmath>

#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"
#include "natlm/team/team_summary_codec.hpp"

namespace natlm::team {

BudgetParams BudgetParams::fromConfig(const Config& c) {
  BudgetParams p;
  p.team_messages_per_game = c.integer("team_messages_per_game", 1, 100000);
  p.robots = c.integer("robots", 1, 20);
  p.game_s = c.number("game_s", 1.0, 36000.0);
  p.reserve_fraction = c.number("reserve_fraction", 0.0, 0.5);
  p.reserve_open_s = c.number("reserve_open_s", 0.0, 36000.0);
  p.burst = c.integer("burst", 0, 100);
  p.min_interval_s = c.number("min_interval_s", 0.0, 600.0);
  p.heartbeat_s = c.number("heartbeat_s", 0.0, 3600.0);
  p.pose_change_m = c.number("pose_change_m", 0.0, 20.0);
  p.theta_change_deg = c.number("theta_change_deg", 0.0, 180.0);
  p.mode_change_deg = c.number("mode_change_deg", 0.0, 180.0);
  p.confidence_change = c.number("confidence_change", 0.0, 1.0);
  p.max_payload_bytes = c.integer("max_payload_bytes", 1, 65535);
  if (p.max_payload_bytes < static_cast<int>(kTeamSummaryBytes))
    throw ConfigError(c.origin() + ": max_payload_bytes " + std::to_string(p.max_payload_bytes) +
                      " is below the team summary's encoded size of " + std::to_string(kTeamSummaryBytes) + " bytes");
  c.rejectUnknownKeys();
  return p;
}

BudgetLimiter::BudgetLimiter(const BudgetParams& params)
    : params_(params),
      budget_(params.team_messages_per_game / std::max(1, params.robots)),
      reserve_(static_cast<int>(std::ceil(budget_ * params.reserve_fraction))) {}

int BudgetLimiter::allowance(double t, bool urgent) const {
  const int spendable = budget_ - reserve_;
  // Linear pacing: by time t a robot may have used its share of the spendable budget, plus a burst.
  const double frac = std::clamp(t / params_.game_s, 0.0, 1.0);
  int allowed = std::min(spendable, static_cast<int>(std::floor(spendable * frac)) + params_.burst);
  if (urgent || t >= params_.game_s - params_.reserve_open_s) allowed = budget_;
  return allowed;
}

bool BudgetLimiter::significant(const TeamSummary& s) const {
  if (!have_last_) return true;
  if (std::hypot(s.x_m - last_.x_m, s.y_m - last_.y_m) >= params_.pose_change_m) return true;
  if (angularDistance(s.theta_deg, last_.theta_deg) >= params_.theta_change_deg) return true;
  if (std::fabs(s.heading_confidence - last_.heading_confidence) >= params_.confidence_change) return true;
  if (s.n_modes != last_.n_modes) return true;
  // A mode is the camera's centre-heading: against the body (less the camera's yaw), so that a head
  // scanning from side to side is no news by itself.
  for (int i = 0; i < s.n_modes; ++i)
    if (angularDistance(s.modes[static_cast<std::size_t>(i)].mean_deg - s.camera_yaw_deg,
                        last_.modes[static_cast<std::size_t>(i)].mean_deg - last_.camera_yaw_deg) >=
        params_.mode_change_deg)
      return true;
  return false;
}

bool BudgetLimiter::offer(const TeamSummary& s, double t) {
  // Urgent: a change of the fallen / lost / penalised flags is news teammates need now.
  constexpr std::uint8_t kUrgentFlags = TeamSummary::kFallen | TeamSummary::kLost | TeamSummary::kPenalised;
  const bool urgent = have_last_ && ((s.flags ^ last_.flags) & kUrgentFlags) != 0;
  if (t - last_sent_s_ < params_.min_interval_s) {
    last_reason_ = "interval";
    return false;
  }
  const bool heartbeat = t - last_sent_s_ >= params_.heartbeat_s;
  if (!urgent && !heartbeat && !significant(s)) {
    last_reason_ = "no change";
    return false;
  }
  if (sent_ >= allowance(t, urgent)) {
    last_reason_ = "budget";
    return false;
  }
  ++sent_;
  last_sent_s_ = t;
  last_ = s;
  have_last_ = true;
  last_reason_ = "";
  return true;
}

}  // namespace natlm::team
