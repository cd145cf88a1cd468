// The team channel's authentication (team/team_auth.hpp): a forged, a replayed and a foreign-team
// message are each dropped and counted; what is sealed under the team's key opens once.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/team/survey_codec.hpp"
#include "natlm/team/team_auth.hpp"
#include "natlm/team/team_summary_codec.hpp"
#include "refusals.hpp"

using namespace natlm;
using team::TeamAuthenticator;
using team::TeamMessageKind;

namespace {

std::vector<std::uint8_t> sealedSummary(TeamAuthenticator& a, std::uint8_t team_no, std::uint8_t player) {
  TeamSummary s;
  s.stamp_us = 1'000'000;
  s.team = team_no;
  s.player = player;
  std::vector<std::uint8_t> buf(team::kTeamSummaryBytes + team::kTeamAuthBytes);
  team::encodeTeamSummary(
      s, std::span<std::uint8_t, team::kTeamSummaryBytes>(buf.data(), team::kTeamSummaryBytes));
  EXPECT_EQ(a.seal(TeamMessageKind::kSummary, buf, team::kTeamSummaryBytes), buf.size());
  return buf;
}

team::TeamKey key(std::uint8_t fill) {
  team::TeamKey k;
  k.bytes.fill(fill);
  return k;
}

}  // namespace

TEST(TeamAuth, ASealedMessageOpensOnceAndItsPayloadDecodes) {
  TeamAuthenticator tx(key(7), 3), rx(key(7), 3);
  const auto m = sealedSummary(tx, 3, 2);
  std::size_t len = 0;
  ASSERT_EQ(rx.open(TeamMessageKind::kSummary, m, len), nullptr);
  EXPECT_EQ(len, team::kTeamSummaryBytes);
  TeamSummary s;
  EXPECT_EQ(team::decodeTeamSummary(std::span<const std::uint8_t>(m.data(), len), s), nullptr);
  EXPECT_EQ(s.player, 2);
  EXPECT_EQ(rx.stats().accepted, 1u);
  EXPECT_EQ(rx.stats().dropped(), 0u);
  EXPECT_EQ(tx.stats().sealed, 1u);
}

TEST(TeamAuth, ForgedReplayedAndForeignTeamMessagesAreDroppedAndCounted) {
  TeamAuthenticator tx(key(7), 3), rx(key(7), 3);
  std::size_t len = 0;
  // Replayed: the same message twice, and an older one after a newer.
  const auto first = sealedSummary(tx, 3, 2), second = sealedSummary(tx, 3, 2);
  ASSERT_EQ(rx.open(TeamMessageKind::kSummary, first, len), nullptr);
  EXPECT_STREQ(rx.open(TeamMessageKind::kSummary, first, len), "replayed");
  ASSERT_EQ(rx.open(TeamMessageKind::kSummary, second, len), nullptr);
  EXPECT_STREQ(rx.open(TeamMessageKind::kSummary, first, len), "replayed");
  // Forged: one bit of the payload, of the counter or of the tag changed; another key; another kind.
  for (std::size_t at : {std::size_t{14}, team::kTeamSummaryBytes + 1, team::kTeamSummaryBytes + 20}) {
    auto f = sealedSummary(tx, 3, 2);
    f[at] ^= 0x01;
    EXPECT_STREQ(rx.open(TeamMessageKind::kSummary, f, len), "forged") << at;
  }
  TeamAuthenticator stranger(key(9), 3);
  EXPECT_STREQ(rx.open(TeamMessageKind::kSummary, sealedSummary(stranger, 3, 2), len), "forged");
  EXPECT_STREQ(rx.open(TeamMessageKind::kSurveyChunk, sealedSummary(tx, 3, 2), len), "forged");
  // Foreign team: team 9's message (even under the same key) is not for team 3.
  TeamAuthenticator team9(key(7), 9);
  EXPECT_STREQ(rx.open(TeamMessageKind::kSummary, sealedSummary(team9, 9, 2), len), "foreign team");
  // Too short to hold a header and the trailer.
  const std::vector<std::uint8_t> tiny(10, 3);
  EXPECT_STREQ(rx.open(TeamMessageKind::kSummary, tiny, len), "malformed");
  const auto st = rx.stats();
  EXPECT_EQ(st.accepted, 2u);
  EXPECT_EQ(st.replayed, 2u);
  EXPECT_EQ(st.forged, 5u);
  EXPECT_EQ(st.foreign_team, 1u);
  EXPECT_EQ(st.malformed, 1u);
  EXPECT_EQ(st.dropped(), 9u);
}

TEST(TeamAuth, EachPlayerAndKindHasItsOwnReplayWindow) {
  TeamAuthenticator a(key(7), 3), b(key(7), 3), rx(key(7), 3);
  std::size_t len = 0;
  const auto from_b = sealedSummary(b, 3, 4);  // sealed first: an older counter
  ASSERT_EQ(rx.open(TeamMessageKind::kSummary, sealedSummary(a, 3, 2), len), nullptr);
  EXPECT_EQ(rx.open(TeamMessageKind::kSummary, from_b, len), nullptr) << "another player's window";
}

TEST(TeamAuth, ASurveyChunkOfTenBandsFitsTheLeagueLimitSealed) {
  team::SurveyChunk c;
  c.team = 3, c.player = 1, c.views = 1, c.chunks = 1;
  c.n = team::kSurveyAuthBandsPerChunk;
  for (int i = 0; i < c.n; ++i)
    c.bands[static_cast<std::size_t>(i)] = {50.0f - 8.0f * static_cast<float>(i),
                                            44.0f - 8.0f * static_cast<float>(i),
                                            100,
                                            128,
                                            128,
                                            false,
                                            false};
  std::array<std::uint8_t, 128> buf{};
  const std::size_t n = team::encodeSurveyChunk(
      c, std::span<std::uint8_t, team::kSurveyMaxBytes>(buf.data(), team::kSurveyMaxBytes));
  ASSERT_GT(n, 0u);
  TeamAuthenticator tx(key(1), 3), rx(key(1), 3);
  const std::size_t sealed = tx.seal(TeamMessageKind::kSurveyChunk, buf, n);
  EXPECT_EQ(sealed, 122u);
  std::size_t len = 0;
  ASSERT_EQ(rx.open(TeamMessageKind::kSurveyChunk, std::span<const std::uint8_t>(buf.data(), sealed), len),
            nullptr);
  team::SurveyChunk back;
  EXPECT_EQ(team::decodeSurveyChunk(std::span<const std::uint8_t>(buf.data(), len), back), nullptr);
  EXPECT_EQ(back.n, team::kSurveyAuthBandsPerChunk);
}

TEST(TeamAuth, TheKeyComesFromConfigAndABadOneIsNamed) {
  const auto demo =
      team::loadTeamKey(Config::load(std::string(NATLM_SOURCE_DIR) + "/config/dds/team_auth.yml"));
  EXPECT_EQ(demo.bytes, team::demoTeamKey().bytes);
  const std::string hex(64, 'a');
  EXPECT_EQ(team::teamKeyFromText(hex, "k").bytes, key(0xaa).bytes);
  for (const std::string& bad : {std::string("0123"), std::string(64, 'g'), std::string(65, 'a')}) {
    try {
      (void)team::loadTeamKey(Config::fromString("%YAML:1.0\n---\nkey: \"" + bad + "\"\n", "team_auth.yml"));
      ADD_FAILURE() << bad << " was taken as a key";
    } catch (const ConfigError& e) {
      natlm::testsupport::noteRefusal(e.what());
      EXPECT_NE(std::string(e.what()).find("team_auth.yml: key"), std::string::npos) << e.what();
    }
  }
}
