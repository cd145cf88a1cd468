// The team channel authenticated end to end over Fast DDS on loopback: a TeamSummary of another
// team, a forged and a replayed one are dropped and counted by the bus (dropped_invalid) and by
// cause (dds::teamSummaryAuthStats); on a survey link with authentication, the same by cause in
// its stats.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "dds_test_support.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/dds/team_payload_link.hpp"
#include "natlm/team/survey_codec.hpp"
#include "natlm/team/team_auth.hpp"
#include "natlm/team/team_summary_codec.hpp"

using namespace natlm;
using namespace natlm::dds;
using namespace std::chrono_literals;

namespace {

std::string testName() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

template <class Poll, class F>
bool pollUntil(Poll poll, F done) {
  const auto end = std::chrono::steady_clock::now() + 5s;
  while (!done() && std::chrono::steady_clock::now() < end) poll();
  return done();
}

/// A summary of `team_no` sealed by `auth` as a sender of that team would put it on the topic.
idl::TeamSummary sealed(team::TeamAuthenticator& auth, std::uint8_t team_no, float x_m) {
  TeamSummary s;
  s.stamp_us = 5;
  s.team = team_no;
  s.player = 2;
  s.x_m = x_m;
  idl::TeamSummary out;
  out.team(team_no);
  out.player(2);
  auto& p = out.payload();
  team::encodeTeamSummary(
      s, std::span<std::uint8_t, team::kTeamSummaryBytes>(p.data(), team::kTeamSummaryBytes));
  EXPECT_EQ(auth.seal(team::TeamMessageKind::kSummary, std::span<std::uint8_t>(p), team::kTeamSummaryBytes),
            p.size());
  return out;
}

}  // namespace

TEST(TeamChannelAuth, ForeignForgedAndReplayedSummariesAreDroppedAndCounted) {
  // This process: team 0 under the demo key (the default configureTeamSummaryAuth sets again here).
  configureTeamSummaryAuth(team::demoTeamKey(), 0);
  const int domain = test::domainFor(testName());
  const std::string topic = "natlm/test/team_auth/" + std::to_string(domain);
  DdsBus rx(test::localOptions("natlm_local_shm", domain, true));
  DdsBus tx(test::localOptions("natlm_local_shm", domain, true));
  std::vector<TeamSummary> got;
  rx.subscribe<TeamSummary>(topic, [&](const TeamSummary& s) { got.push_back(s); });
  tx.advertise(topic, "TeamSummary");
  ASSERT_TRUE(tx.waitForMatch(topic, 1, 5000ms));
  team::TeamAuthenticator team9(team::demoTeamKey(), 9), mate(team::demoTeamKey(), 0);
  team::TeamKey other;
  other.bytes.fill(0x5A);
  team::TeamAuthenticator forger(other, 0);
  tx.publishIdl(topic, sealed(team9, 9, 1.0f));   // a publisher set to team 9
  tx.publishIdl(topic, sealed(forger, 0, 2.0f));  // team 0, not under the team's key
  idl::TeamSummary tampered = sealed(mate, 0, 3.0f);
  tampered.payload()[14] ^= 0x10;  // x changed after sealing
  tx.publishIdl(topic, tampered);
  const idl::TeamSummary good = sealed(mate, 0, 4.0f);
  tx.publishIdl(topic, good);
  tx.publishIdl(topic, good);  // replayed
  TeamSummary own;
  own.stamp_us = 6;
  own.player = 3;
  own.x_m = 5.0f;
  tx.publish(topic, own);  // sealed by this process's own toIdl: accepted
  ASSERT_TRUE(pollUntil([&] { rx.waitForData(20ms), rx.poll(); },
                        [&] { return got.size() == 2 && rx.stats(topic).dropped_invalid == 4; }));
  EXPECT_FLOAT_EQ(got[0].x_m, 4.0f);
  EXPECT_FLOAT_EQ(got[1].x_m, 5.0f);
  const team::TeamAuthStats st = teamSummaryAuthStats();
  EXPECT_EQ(st.foreign_team, 1u);
  EXPECT_EQ(st.forged, 2u);
  EXPECT_EQ(st.replayed, 1u);
  EXPECT_EQ(st.accepted, 2u);
  std::printf("team summary auth: accepted %llu, foreign team %llu, forged %llu, replayed %llu\n",
              static_cast<unsigned long long>(st.accepted), static_cast<unsigned long long>(st.foreign_team),
              static_cast<unsigned long long>(st.forged), static_cast<unsigned long long>(st.replayed));
}

TEST(TeamChannelAuth, ASurveyLinkWithAuthenticationDropsWhatIsNotItsTeams) {
  const int domain = test::domainFor(testName());
  auto options = [&](std::uint8_t team_no) {
    TeamPayloadLinkOptions o;
    o.profile_files = {std::string(NATLM_SOURCE_DIR) + "/config/dds/team.xml",
                       std::string(NATLM_SOURCE_DIR) + "/config/demo/survey_dds.xml"};
    o.participant_profile = "natlm_team";
    o.domain_id = domain;
    o.topic = "natlm/test/survey_auth_" + std::to_string(::getpid());
    o.writer_profile = "natlm_survey_writer";
    o.reader_profile = "natlm_survey_reader";
    o.authenticate = true;
    o.team = team_no;
    return o;
  };
  TeamPayloadLink rx(options(0)), tx(options(0)), foreign(options(9));
  TeamPayloadLinkOptions raw = options(0);
  raw.authenticate = false;  // sends unsealed bytes: forged as far as a receiver can tell
  TeamPayloadLink unsealed(raw);
  ASSERT_TRUE(rx.waitForMatch(4, 5000ms));
  ASSERT_TRUE(tx.waitForMatch(4, 5000ms));
  ASSERT_TRUE(foreign.waitForMatch(4, 5000ms));
  ASSERT_TRUE(unsealed.waitForMatch(4, 5000ms));
  team::SurveyDigest d;
  d.team = 0, d.player = 2, d.n = 1;
  d.players[0] = 2, d.views[0] = 0x7;
  team::SurveyPayload p{};
  const std::size_t n = team::encodeSurveyDigest(d, p);
  ASSERT_GT(n, 0u);
  const std::span<const std::uint8_t> digest(p.data(), n);
  EXPECT_TRUE(tx.send(0, 2, digest));
  d.team = 9;
  team::SurveyPayload p9{};
  EXPECT_TRUE(foreign.send(9, 2, std::span<const std::uint8_t>(p9.data(), team::encodeSurveyDigest(d, p9))));
  EXPECT_TRUE(unsealed.send(0, 2, digest));
  const std::vector<std::uint8_t> too_long(kTeamPayloadMaxBytes - team::kTeamAuthBytes + 1, 0);
  EXPECT_FALSE(tx.send(0, 2, too_long));  // no room for the trailer
  std::vector<std::vector<std::uint8_t>> got;
  auto poll = [&] {
    rx.waitForData(20ms);
    rx.poll([&](std::uint8_t, std::span<const std::uint8_t> b) { got.emplace_back(b.begin(), b.end()); });
  };
  ASSERT_TRUE(pollUntil(poll, [&] {
    return got.size() == 1 && rx.stats().dropped_foreign_team == 1 && rx.stats().dropped_forged == 1;
  }));
  EXPECT_EQ(got[0], std::vector<std::uint8_t>(digest.begin(), digest.end()));
  team::SurveyDigest back;
  EXPECT_EQ(team::decodeSurveyDigest(got[0], back), nullptr);
  EXPECT_EQ(rx.stats().dropped_replayed, 0u);
}
