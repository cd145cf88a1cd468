#pragma once
// team_summary: what this robot tells its teammates. Takes the filter's PoseHypotheses and the
// latest HeadingLikelihood, compacts them (best hypothesis, its covariance as standard deviations
// and a correlation, the heading as up to 3 von Mises modes) and offers the result to the budget
// limiter every tick; what the limiter lets through is published on natlm/team/summary (a 48-byte
// payload: team_summary_codec.hpp).
#include <cstdint>

#include "natlm/interfaces/module.hpp"
#include "natlm/team/budget_limiter.hpp"

namespace natlm::team {

inline constexpr PortInfo kTeamSummaryInputs[] = {
    port<PoseHypotheses>("natlm/pose", 30.0, "the filter's hypotheses"),
    port<HeadingLikelihood>("natlm/heading", 30.0, "this robot's heading likelihood")};
inline constexpr PortInfo kTeamSummaryOutputs[] = {port<TeamSummary>(
    "natlm/team/summary", 1.0, "budget-limited summary for teammates (about 1 per second)")};
inline constexpr ParameterInfo kTeamSummaryParameters[] = {
    {"stale_ms", "ms", 1, 60000, "inputs older than this are not flagged valid"},
    {"budget.team_messages_per_game", "", 1, 100000, "messages per team per game (league rule)"},
    {"budget.robots", "", 1, 20, "robots sharing the team budget"},
    {"budget.game_s", "s", 1, 36000, "seconds of play"},
    {"budget.reserve_fraction", "", 0, 0.5, "share of a robot's budget kept for the end / urgent news"},
    {"budget.reserve_open_s", "s", 0, 36000, "the reserve opens this many seconds before the end"},
    {"budget.burst", "", 0, 100, "messages the pacing may run ahead of its line"},
    {"budget.min_interval_s", "s", 0, 600, "seconds between two messages of one robot, at least"},
    {"budget.heartbeat_s", "s", 0, 3600, "send at least this often when the budget allows"},
    {"budget.pose_change_m", "m", 0, 20, "a pose move this large is news"},
    {"budget.theta_change_deg", "deg", 0, 180, "a heading change this large is news"},
    {"budget.mode_change_deg", "deg", 0, 180, "a heading mode moving this much is news"},
    {"budget.confidence_change", "", 0, 1, "a heading confidence change this large is news"},
    {"budget.max_payload_bytes", "B", 48, 65535, "league limit on one message"}};
inline constexpr ModuleInfo kTeamSummaryModule{"team_summary",
                                               "0.2.0",
                                               "budget-limited pose and heading summary for teammates",
                                               "runtime/team_summary.yml",
                                               kTeamSummaryInputs,
                                               kTeamSummaryOutputs,
                                               kTeamSummaryParameters};

class TeamSummaryModule final : public Module {
 public:
  TeamSummaryModule(const Config& config, const RobotIdentity& robot);
  [[nodiscard]] const ModuleInfo& info() const override { return kTeamSummaryModule; }
  void connect(Bus& bus) override;
  void tick(Bus& bus, std::int64_t now_us) override;

 private:
  std::uint8_t team_, player_;
  std::int64_t stale_us_;
  BudgetLimiter limiter_;
  TeamSummary s_{};
  std::int64_t start_us_ = 0, pose_us_ = 0, heading_us_ = 0;
};

}  // namespace natlm::team
