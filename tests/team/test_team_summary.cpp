// Team summary codec, von Mises compaction and the budget limiter (no DDS involved).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"
#include "natlm/team/budget_limiter.hpp"
#include "natlm/team/team_summary_codec.hpp"
#include "natlm/team/von_mises.hpp"
#include "refusals.hpp"

using namespace natlm;
using namespace natlm::team;

namespace {

TeamSummary sampleSummary() {
  TeamSummary s;
  s.stamp_us = 123456789012;
  s.team = 17;
  s.player = 3;
  s.flags = TeamSummary::kHeadingValid | TeamSummary::kPoseValid;
  s.sequence = 65000;
  s.x_m = -3.217f;
  s.y_m = 2.004f;
  s.theta_deg = 359.996f;  // rounds to 36000 hundredths: must wrap to 0, not overflow the range
  s.std_x_m = 0.1234f;
  s.std_y_m = 0.5f;
  s.corr_xy = -0.5f;
  s.std_theta_deg = 12.34f;
  s.heading_confidence = 0.6f;
  s.camera_yaw_deg = -47.125f;
  s.n_modes = 2;
  s.modes[0] = VonMisesMode{10.0f, 30.5f, 0.6f};
  s.modes[1] = VonMisesMode{190.25f, 12.0f, 0.3f};
  return s;
}

}  // namespace

TEST(TeamSummaryCodec, FitsTheLeagueLimitAndRoundTripsWithinQuantisation) {
  static_assert(kTeamSummaryBytes <= 128);
  const TeamSummary s = sampleSummary();
  const auto bytes = encodeTeamSummary(s);
  TeamSummary d;
  ASSERT_EQ(decodeTeamSummary(bytes, d), nullptr);
  EXPECT_EQ(d.stamp_us, s.stamp_us);
  EXPECT_EQ(d.team, 17);
  EXPECT_EQ(d.player, 3);
  EXPECT_EQ(d.flags, s.flags);
  EXPECT_EQ(d.sequence, 65000);
  EXPECT_NEAR(d.x_m, -3.22f, 1e-4f);  // centimetres
  EXPECT_NEAR(d.y_m, 2.00f, 1e-4f);
  EXPECT_NEAR(d.theta_deg, 0.0f, 1e-4f);
  EXPECT_NEAR(d.std_x_m, 0.123f, 1e-4f);           // millimetres
  EXPECT_NEAR(d.corr_xy, -64.0f / 127.0f, 1e-5f);  // round(-63.5) = -64
  EXPECT_NEAR(d.std_theta_deg, 12.34f, 1e-3f);
  EXPECT_NEAR(d.heading_confidence, 153.0f / 255.0f, 1e-6f);
  EXPECT_NEAR(d.camera_yaw_deg, -47.13f, 1e-4f);  // hundredths of a degree
  ASSERT_EQ(d.n_modes, 2);
  EXPECT_NEAR(d.modes[1].mean_deg, 190.25f, 1e-3f);
  EXPECT_NEAR(d.modes[0].kappa, 30.5f, 1e-3f);
  EXPECT_NEAR(d.modes[0].weight, 153.0f / 255.0f, 1e-6f);  // floor(0.6 * 255) = 153
  EXPECT_EQ(verify(d, VerifyContext{}), nullptr);
}

TEST(TeamSummaryCodec, ClampsOutOfRangeValuesInsteadOfWrapping) {
  TeamSummary s = sampleSummary();
  s.x_m = 1000.0f;            // beyond int16 centimetres
  s.std_x_m = -1.0f;          // negative: clamps to 0
  s.modes[0].kappa = 1e9f;    // beyond 6553.5
  s.camera_yaw_deg = 250.0f;  // beyond the head's reach: clamps to 180
  TeamSummary d;
  ASSERT_EQ(decodeTeamSummary(encodeTeamSummary(s), d), nullptr);
  EXPECT_NEAR(d.x_m, 327.67f, 1e-3f);
  EXPECT_EQ(d.camera_yaw_deg, 180.0f);
  EXPECT_EQ(d.std_x_m, 0.0f);
  EXPECT_NEAR(d.modes[0].kappa, 6553.5f, 1e-2f);
}

TEST(TeamSummaryCodec, RejectsCorruptPayloads) {
  auto bytes = encodeTeamSummary(sampleSummary());
  TeamSummary d;
  EXPECT_STREQ(decodeTeamSummary(std::span<const std::uint8_t>(bytes.data(), 47), d), "payload size");
  auto flipped = bytes;
  flipped[20] ^= 0x10;
  EXPECT_STREQ(decodeTeamSummary(flipped, d), "checksum");
  // A well-formed checksum over an impossible field: n_modes = 7, a camera yaw of 180.01 degrees.
  auto withCrc = [](TeamSummaryPayload b) {
    const auto crc = crc16(std::span<const std::uint8_t>(b.data(), 46));
    b[46] = static_cast<std::uint8_t>(crc & 0xFF);
    b[47] = static_cast<std::uint8_t>(crc >> 8);
    return b;
  };
  auto bad = bytes;
  bad[28] = 7;
  EXPECT_STREQ(decodeTeamSummary(withCrc(bad), d), "mode count");
  bad = bytes;
  bad[44] = 18001 & 0xFF;
  bad[45] = 18001 >> 8;
  EXPECT_STREQ(decodeTeamSummary(withCrc(bad), d), "camera yaw out of range");
  // A payload written before the yaw was defined (bytes 44-45 reserved, zero): a straight head.
  bad[44] = bad[45] = 0;
  ASSERT_EQ(decodeTeamSummary(withCrc(bad), d), nullptr);
  EXPECT_EQ(d.camera_yaw_deg, 0.0f);
}

TEST(TeamSummaryCodec, Crc16MatchesTheStandardCheckValue) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16(check), 0x29B1);  // CRC-16/CCITT-FALSE check value
}

TEST(VonMises, KappaInverseMatchesKnownValues) {
  // A1(kappa) = I1/I0: A1(1) = 0.4464, A1(10) = 0.9486 (tables); the approximation is within 2 %.
  EXPECT_NEAR(kappaFromResultant(0.4464), 1.0, 0.02);
  EXPECT_NEAR(kappaFromResultant(0.9486), 10.0, 0.2);
  EXPECT_NEAR(kappaFromResultant(0.0), 0.0, 1e-12);
}

TEST(VonMises, FitRecoversTwoModesAndReconstructionIsClose) {
  // Ground truth: 0.5 vM(40, 50) + 0.3 vM(220, 20) + 0.2 uniform.
  const std::vector<VonMisesMode> truth{{40.0f, 50.0f, 0.5f}, {220.0f, 20.0f, 0.3f}};
  std::vector<float> p(360);
  reconstructLikelihood(truth, p);
  std::array<VonMisesMode, 3> fit{};
  const int n = fitVonMises(p, fit);
  ASSERT_GE(n, 2);
  EXPECT_NEAR(fit[0].mean_deg, 40.0f, 1.0f);
  EXPECT_NEAR(fit[1].mean_deg, 220.0f, 1.0f);
  EXPECT_NEAR(fit[0].weight, 0.5f, 0.08f);
  EXPECT_NEAR(fit[1].weight, 0.3f, 0.08f);
  EXPECT_NEAR(fit[0].kappa, 50.0f, 15.0f);
  std::vector<float> back(360);
  reconstructLikelihood(std::span<const VonMisesMode>(fit.data(), static_cast<std::size_t>(n)), back);
  double tv = 0.0;  // total variation distance, 0..1
  for (int k = 0; k < 360; ++k) tv += 0.5 * std::fabs(p[k] - back[k]);
  EXPECT_LT(tv, 0.08);
  double sum = 0.0;
  for (float x : back) sum += x;
  EXPECT_NEAR(sum, 1.0, 1e-5);
}

TEST(VonMises, FlatLikelihoodGivesNoMode) {
  std::vector<float> p(360, 1.0f / 360.0f);
  std::array<VonMisesMode, 3> fit{};
  EXPECT_EQ(fitVonMises(p, fit), 0);
}

namespace {

BudgetParams testBudget() {
  return BudgetParams::fromConfig(Config::fromString(
      "%YAML:1.0\nteam_messages_per_game: 1200\nrobots: 5\ngame_s: 1200.0\nreserve_fraction: 0.1\n"
      "reserve_open_s: 60.0\nburst: 3\nmin_interval_s: 1.0\nheartbeat_s: 10.0\npose_change_m: 0.5\n"
      "theta_change_deg: 20.0\nmode_change_deg: 20.0\nconfidence_change: 0.25\nmax_payload_bytes: 128\n",
      "budget.yaml"));
}

}  // namespace

TEST(BudgetLimiter, MissingOrTooSmallLimitsFailNamingTheKey) {
  try {
    (void)BudgetParams::fromConfig(Config::fromString("%YAML:1.0\nteam_messages_per_game: 1200\n", "t.yaml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("robots"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      (void)BudgetParams::fromConfig(Config::fromString(
          "%YAML:1.0\nteam_messages_per_game: 1200\nrobots: 5\ngame_s: 1200.0\nreserve_fraction: 0.1\n"
          "reserve_open_s: 60.0\nburst: 3\nmin_interval_s: 1.0\nheartbeat_s: 10.0\npose_change_m: 0.5\n"
          "theta_change_deg: 20.0\nmode_change_deg: 20.0\nconfidence_change: 0.25\nmax_payload_bytes: 40\n")),
      ConfigError);
}

TEST(BudgetLimiter, SimulatedGameOfAFastMovingTeamStaysUnderTheLeagueLimit) {
  // Five robots, 30 Hz, 20 minutes, each pose changing a lot all the time (worst case).
  const BudgetParams params = testBudget();
  int team_sent = 0;
  for (int robot = 0; robot < 5; ++robot) {
    BudgetLimiter lim(params);
    EXPECT_EQ(lim.budget(), 240);
    EXPECT_EQ(lim.reserve(), 24);
    double last = -1e9;
    int before_reserve_window = 0;
    TeamSummary s;
    s.player = static_cast<std::uint8_t>(robot + 1);
    s.stamp_us = 1;
    for (int f = 0; f < 1200 * 30; ++f) {
      const double t = f / 30.0;
      s.x_m = static_cast<float>(std::fmod(t * 0.9, 9.0) - 4.5);  // walks 0.9 m/s across the field
      s.theta_deg = static_cast<float>(wrap360(t * 30.0));
      if (lim.offer(s, t)) {
        EXPECT_GE(t - last, params.min_interval_s - 1e-9);
        last = t;
        if (t < params.game_s - params.reserve_open_s) ++before_reserve_window;
      }
    }
    EXPECT_LE(lim.sent(), lim.budget());
    EXPECT_GE(lim.sent(), lim.budget() - 2);                         // the budget gets used
    EXPECT_LE(before_reserve_window, lim.budget() - lim.reserve());  // the reserve was kept
    team_sent += lim.sent();
  }
  EXPECT_LE(team_sent, 1200);
}

TEST(BudgetLimiter, StandingStillSendsHeartbeatsOnlyAndUrgentNewsGoesOut) {
  BudgetLimiter lim(testBudget());
  TeamSummary s;
  s.player = 1;
  s.stamp_us = 1;
  int sent = 0;
  for (int f = 0; f < 300 * 30; ++f) sent += lim.offer(s, f / 30.0) ? 1 : 0;  // 5 minutes, no change
  EXPECT_EQ(sent, 30);                                                        // t = 0, 10, ..., 290
  // Falling is news: it goes out at the next allowed instant (min interval after the last send).
  s.flags = TeamSummary::kFallen;
  EXPECT_TRUE(lim.offer(s, 291.0));
  EXPECT_FALSE(lim.offer(s, 291.5));
  EXPECT_STREQ(lim.lastReason(), "interval");
}

TEST(BudgetLimiter, AScanningHeadIsNoNewsAModeThatMovesIs) {
  BudgetLimiter lim(testBudget());
  TeamSummary s;
  s.player = 1;
  s.n_modes = 1;
  s.modes[0] = VonMisesMode{100.0f, 40.0f, 0.8f};
  ASSERT_TRUE(lim.offer(s, 0.0));
  // The head turns 45 degrees: the camera's centre-heading moves with it, the body's does not.
  s.camera_yaw_deg = 45.0f;
  s.modes[0].mean_deg = 145.0f;
  EXPECT_FALSE(lim.offer(s, 2.0));
  EXPECT_STREQ(lim.lastReason(), "no change");
  s.modes[0].mean_deg = 175.0f;  // 30 degrees more than the head explains
  EXPECT_TRUE(lim.offer(s, 4.0));
}

TEST(BudgetLimiter, PacingRefusesAnEarlyBurst) {
  BudgetLimiter lim(testBudget());
  TeamSummary s;
  s.player = 1;
  int sent = 0;
  for (int i = 0; i < 20; ++i) {
    s.x_m = static_cast<float>(i);  // every offer is a significant change
    sent += lim.offer(s, static_cast<double>(i) * 1.0) ? 1 : 0;
  }
  // By t = 19 s the pacing line allows floor(216 * 19 / 1200) + 3 = 6 messages.
  EXPECT_EQ(sent, 6);
  EXPECT_STREQ(lim.lastReason(), "budget");
}
