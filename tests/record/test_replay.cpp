// natlm replay: a log recorded from `natlm run` (synthetic heading source -> echo), its headings
// replayed into a host that runs only echo, reproduce the recorded echo outputs byte for byte.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <map>

#include "dds_test_support.hpp"
#include "natlm/record/mcap_reader.hpp"
#include "natlm/record/replay_plan.hpp"
#include "record_test_support.hpp"
#include "refusals.hpp"
#include "replay_test_support.hpp"
#include "scratch.hpp"

using namespace natlm;
using namespace std::chrono_literals;
using natlm::dds::test::domainFor;
using record::test::byStamp;
using record::test::Child;
using record::test::recordArgs;

namespace {

std::string testName() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }
const std::string kSrc = NATLM_SOURCE_DIR;

}  // namespace

TEST(ReplayCommand, EchoRerunOnReplayedHeadingsGivesTheRecordedOutputs) {
  natlm::testsupport::ScratchDir dir;
  const int da = domainFor(testName() + "-a");
  int db = domainFor(testName() + "-b");
  if (db == da) db = (da + 1) % 232;
  const std::string heading = "natlm/heading", echo = "natlm/heading_echo";

  // The recorded run: the synthetic source and echo in one host.
  {
    Child rec(NATLM_EXE, recordArgs(dir.file("a.mcap"), da, {heading, echo + "=HeadingLikelihood"}),
              dir.file("rec_a.log"));
    ASSERT_TRUE(rec.waitFor("natlm record: recording", 20s)) << rec.output();
    Child run(NATLM_EXE,
              {"run", "--config", kSrc + "/config/runtime/demo_local.yml", "--domain", std::to_string(da),
               "--seconds", "3", "--quiet", "--set", "echo.max_age_ms=0"},
              dir.file("run_a.log"));
    ASSERT_EQ(run.wait(60s), 0) << run.output();
    rec.signal(SIGINT);
    ASSERT_EQ(rec.wait(30s), 0) << rec.output();
  }
  const record::McapLog a = record::loadMcap(dir.file("a.mcap"));
  ASSERT_TRUE(a.complete) << a.error;
  const auto a_heading = byStamp(a, heading), a_echo = byStamp(a, echo);
  ASSERT_GT(a_heading.size(), 45u);  // 3 s at 30 Hz, less what went before discovery
  ASSERT_GT(a_echo.size(), 45u);

  // The rerun: a host with echo only, fed the recorded headings on another domain.
  const std::string config = dir.write(
      "echo_only.yml",
      "%YAML:1.0\n---\nrobot:\n  team: 0\n  player: 1\nstatus_period_s: 1.0\nplugin_dirs: []\nbus: "
      "\"dds\"\ndds:\n"
      "  profile_files: [ \"" +
          kSrc +
          "/config/dds/local.xml\" ]\n  participant_profile: \"natlm_local\"\n"
          "  domain_id: 42\n  writer_profile: \"natlm_sensor_writer\"\n  reader_profile: "
          "\"natlm_sensor_reader\"\n"
          "  stale_after_ms: 0\n  known_players: [ 1, 2, 3, 4, 5, 6, 7 ]\n  check_stamp_age: 0\n"
          "  allow_builtin_transports: 0\nmodules:\n"
          "  - { name: echo, plugin: echo, config: \"" +
          kSrc +
          "/config/runtime/echo.yml\", rate_hz: 30.0,\n"
          "      remap: [ { from: in, to: natlm/heading }, { from: out, to: natlm/heading_echo } ] }\n");
  record::test::rerun(dir.file("a.mcap"), {"--topic", heading}, a_heading.size(),
                      {"run", "--config", config, "--set", "echo.max_age_ms=0"}, db,
                      {echo + "=HeadingLikelihood"}, dir.file("b.mcap"));
  if (HasFatalFailure()) return;
  const record::McapLog b = record::loadMcap(dir.file("b.mcap"));
  ASSERT_TRUE(b.complete) << b.error;
  const auto b_echo = byStamp(b, echo);
  const int matched = record::test::matchedOutputs(a_heading, a_echo, b_echo);
  // Echo keeps the latest input per tick: a replayed sample arriving in the same tick period as the
  // next one is not echoed, so the rerun may echo fewer than the recorded run did, never others.
  std::cout << "recorded: " << a_heading.size() << " headings, " << a_echo.size()
            << " echoes; rerun: " << b_echo.size() << " echoes, " << matched << " equal to a recorded echo\n";
  EXPECT_GE(static_cast<double>(matched), 0.6 * static_cast<double>(a_echo.size()));

  // A log cut in the middle (a crash): replayed up to its last complete record, the cut named.
  const std::string cut = dir.write("cut.mcap", a.bytes.substr(0, a.bytes.size() / 2));
  const record::McapLog c = record::loadMcap(cut);
  ASSERT_FALSE(c.complete);
  Child replay(NATLM_EXE,
               {"replay", cut, "--fast", "--wait-s", "0", "--domain", std::to_string(db), "--topic", heading,
                "--profile-file", kSrc + "/config/dds/local.xml"},
               dir.file("replay_cut.log"));
  ASSERT_EQ(replay.wait(60s), 0) << replay.output();
  std::size_t n = 0;
  for (const auto& m : c.messages) n += c.channel(m.channel_id)->topic == heading ? 1 : 0;
  EXPECT_NE(replay.output().find(cut + ": offset " + std::to_string(c.error_offset) + ": truncated record"),
            std::string::npos)
      << replay.output();
  EXPECT_NE(replay.output().find("published " + std::to_string(n) + ", refused 0"), std::string::npos)
      << replay.output();
}

TEST(ReplayPlan, RoutesChannelsByTheirDomainInLogTimeOrder) {
  natlm::testsupport::ScratchDir dir;
  const std::string path = dir.file("p.mcap");
  {
    record::McapWriter w(path);
    const auto s = w.addSchema("natlm::idl::HeadingLikelihood", "omgidl", "x");
    const auto c1 = w.addChannel(s, "natlm/heading", "cdr", {{"domain", "44"}});
    const auto c2 = w.addChannel(s, "natlm/heading", "cdr", {{"domain", "46"}});
    const auto c3 = w.addChannel(s, "natlm/other", "cdr", {});
    const std::uint8_t d[8] = {0, 1, 0, 0, 0, 1, 0, 0};
    w.addMessage(c1, 0, 300, 1, d, 8);
    w.addMessage(c2, 0, 100, 1, d, 8);
    w.addMessage(c1, 1, 200, 1, d, 8);
    w.addMessage(c3, 0, 250, 1, d, 8);
    w.finish();
  }
  const auto log = record::loadMcap(path);
  record::ReplayOptions o;
  o.topics = {"natlm/heading"};
  o.domain_map = {{46, 50}};
  const auto plan = record::planReplay(log, o);
  ASSERT_EQ(plan.size(), 3u);
  EXPECT_EQ(plan[0].domain, 50);
  EXPECT_EQ(plan[0].offset_ns, 0u);
  EXPECT_EQ(plan[1].domain, 44);
  EXPECT_EQ(plan[1].offset_ns, 100u);
  EXPECT_EQ(plan[2].offset_ns, 200u);
  EXPECT_EQ(plan[2].idl_type, "natlm::idl::HeadingLikelihood");
  o.topics.clear();  // natlm/other has no domain
  try {
    record::planReplay(log, o);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("channel 3 ('natlm/other'): no 'domain'"), std::string::npos)
        << e.what();
  }
  o.domain_override = 7;
  EXPECT_EQ(record::planReplay(log, o).size(), 4u);
}
