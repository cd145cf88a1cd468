#pragma once
// Budget limiter for team summaries: the league allows a team about 1200 messages per game
// (2 x 10 min), shared by its robots. A robot sends when something changed significantly (pose
// moved, heading modes changed, confidence or flags changed) or a heartbeat is due, never faster
// than a minimum interval, never ahead of a linear pacing of its share, and keeps a reserve that
// only opens in the last part of the game or for urgent flag changes (fallen, lost).
#include <cstdint>
#include <string>

#include "natlm/interfaces/representations.hpp"

namespace natlm {
class Config;
}

namespace natlm::team {

struct BudgetParams {
  int team_messages_per_game = 1200;  ///< messages, league limit for the whole team
  int robots = 5;                     ///< robots sharing the budget
  double game_s = 1200.0;             ///< seconds of play (2 halves of 600 s)
  double reserve_fraction = 0.1;      ///< share of a robot's budget kept back, 0..0.5
  double reserve_open_s = 60.0;       ///< the reserve opens this many seconds before the end
  int burst = 3;                      ///< messages the pacing may run ahead of the line
  double min_interval_s = 1.0;        ///< seconds between two messages of one robot, at least
  double heartbeat_s = 10.0;          ///< send at least this often when allowed, seconds
  double pose_change_m = 0.5;         ///< significant pose move, metres
  double theta_change_deg = 20.0;     ///< significant heading change, degrees
  double mode_change_deg =
      20.0;  ///< a heading mode moved by this much against the body (less the camera yaw), degrees
  double confidence_change = 0.25;    ///< significant heading confidence change, 0..1
  int max_payload_bytes = 128;        ///< league limit on one message, bytes (>= kTeamSummaryBytes)

  /// Reads every key of config/dds/team.yml's `budget` section; throws ConfigError naming a
  /// missing or out-of-range key, or a payload limit below the codec's size.
  static BudgetParams fromConfig(const Config& config);
};

class BudgetLimiter {
 public:
  explicit BudgetLimiter(const BudgetParams& params);

  /// Decides whether `s` goes out now, at `game_time_s` seconds into the game; records it if so.
  bool offer(const TeamSummary& s, double game_time_s);

  [[nodiscard]] int budget() const { return budget_; }    ///< this robot's messages per game
  [[nodiscard]] int reserve() const { return reserve_; }  ///< kept for the end / urgent changes
  [[nodiscard]] int sent() const { return sent_; }
  [[nodiscard]] int remaining() const { return budget_ - sent_; }
  /// How many messages may have gone out by `game_time_s` (pacing line + burst, reserve rules).
  [[nodiscard]] int allowance(double game_time_s, bool urgent) const;
  /// Why the last offer() was refused ("" when it was sent): "interval", "budget", "no change".
  [[nodiscard]] const char* lastReason() const { return last_reason_; }

 private:
  [[nodiscard]] bool significant(const TeamSummary& s) const;
  BudgetParams params_;
  int budget_ = 0;
  int reserve_ = 0;
  int sent_ = 0;
  double last_sent_s_ = -1e9;
  bool have_last_ = false;
  TeamSummary last_{};
  const char* last_reason_ = "";
};

}  // namespace natlm::team
