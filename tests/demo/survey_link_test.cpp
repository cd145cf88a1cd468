// TeamPayloadLink, the survey's byte topic, between two participants of this process on a domain
// of this test's own (loopback only: config/dds/team.xml's unicast 127.0.0.1 profile, builtin
// transports refused): bytes arrive unchanged, keyed by the sender's player, a link skips what it
// sent itself, an oversize payload is refused, and a missing profile file fails at construction.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <vector>

#include "natlm/dds/team_payload_link.hpp"
#include "natlm/demo/robot_process.hpp"
#include "refusals.hpp"

using namespace natlm;

namespace {

dds::TeamPayloadLinkOptions options(int domain) {
  dds::TeamPayloadLinkOptions o;
  o.profile_files = {std::string(NATLM_SOURCE_DIR) + "/config/dds/team.xml",
                     std::string(NATLM_SOURCE_DIR) + "/config/demo/survey_dds.xml"};
  o.participant_profile = "natlm_team";
  o.domain_id = domain;
  o.topic = "natlm/test/survey_" + std::to_string(::getpid());
  o.writer_profile = "natlm_survey_writer";
  o.reader_profile = "natlm_survey_reader";
  return o;
}

}  // namespace

TEST(TeamPayloadLink, CarriesBytesBetweenParticipantsOnLoopback) {
  // A domain apart from the demo run test's (domainBaseFor + 4) and from natlm demo's.
  const int domain = (demo::domainBaseFor(::getpid()) + 6) % 216 + 8;
  dds::TeamPayloadLink a(options(domain)), b(options(domain));
  EXPECT_FALSE(a.usesBuiltinTransports());
  // Each writer matches its own reader and the other's; each reader both writers.
  ASSERT_TRUE(a.waitForMatch(2, std::chrono::milliseconds(5000)));
  ASSERT_TRUE(b.waitForMatch(2, std::chrono::milliseconds(5000)));
  const std::vector<std::uint8_t> first = {1, 2, 3, 250}, second(128, 7), oversize(129, 1);
  EXPECT_TRUE(a.send(0, 1, first));
  EXPECT_TRUE(a.send(0, 1, second));
  EXPECT_FALSE(a.send(0, 1, oversize));  // the league's limit
  EXPECT_EQ(a.stats().sent, 2u);
  EXPECT_EQ(a.stats().send_failed, 1u);
  std::vector<std::vector<std::uint8_t>> got;
  std::vector<int> players;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (got.size() < 2 && std::chrono::steady_clock::now() < end) {
    b.waitForData(std::chrono::milliseconds(20));
    b.poll([&](std::uint8_t player, std::span<const std::uint8_t> bytes) {
      players.push_back(player);
      got.emplace_back(bytes.begin(), bytes.end());
    });
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], first);
  EXPECT_EQ(got[1], second);
  EXPECT_EQ(players, (std::vector<int>{1, 1}));
  // The sender's own samples are not handed back to it.
  int own = 0;
  a.poll([&](std::uint8_t, std::span<const std::uint8_t>) { ++own; });
  EXPECT_EQ(own, 0);
}

TEST(TeamPayloadLink, AMissingProfileFileFailsAtConstruction) {
  dds::TeamPayloadLinkOptions o = options(5);
  o.profile_files.push_back("/nonexistent/survey.xml");
  try {
    dds::TeamPayloadLink link(o);
    ADD_FAILURE() << "no error for a missing profile file";
  } catch (const std::runtime_error& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("/nonexistent/survey.xml"), std::string::npos) << e.what();
  }
}
