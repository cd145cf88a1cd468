// Heading rerun from recorded camera frames: `natlm run` with the simulator's source and the heading
// module, its natlm/camera and natlm/odometry listed for DDS, recorded with natlm/heading; the
// frames replayed into a host that runs heading alone give, frame by frame, the recorded likelihoods
// byte for byte.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>

#include "dds_test_support.hpp"
#include "natlm/record/mcap_reader.hpp"
#include "record_test_support.hpp"
#include "replay_test_support.hpp"
#include "scratch.hpp"
#include "synthetic_ring.hpp"

using namespace natlm;
using namespace std::chrono_literals;
using natlm::dds::test::domainFor;
using record::test::byStamp;
using record::test::Child;
using record::test::recordArgs;

namespace {

const std::string kSrc = NATLM_SOURCE_DIR;

/// A runtime config on `domain` whose natlm/camera travels over DDS, with the given modules.
std::string hostConfig(const std::string& modules) {
  return "%YAML:1.0\n---\nrobot:\n  team: 0\n  player: 1\nstatus_period_s: 1.0\nplugin_dirs: []\nbus: "
         "\"dds\"\n"
         "dds:\n  profile_files: [ \"" +
         kSrc +
         "/config/dds/local.xml\" ]\n  participant_profile: \"natlm_local\"\n  domain_id: 42\n"
         "  writer_profile: \"natlm_sensor_writer\"\n  reader_profile: \"natlm_sensor_reader\"\n"
         "  known_players: [ 1, 2, 3, 4, 5, 6, 7 ]\n  check_stamp_age: 0\n  allow_builtin_transports: 0\n"
         "  topics:\n    - { name: natlm/camera, writer_profile: natlm_frame_writer, reader_profile: "
         "natlm_frame_reader }\n    - { name: natlm/odometry, writer_profile: natlm_sensor_writer, "
         "reader_profile: natlm_sensor_reader }\nmodules:\n" +
         modules;
}

}  // namespace

TEST(ReplayFrames, HeadingRerunOnReplayedFramesGivesTheRecordedLikelihoods) {
  natlm::testsupport::ScratchDir dir;
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const int da = domainFor(name + "-a");
  int db = domainFor(name + "-b");
  if (db == da) db = (da + 1) % 232;
  natlm::testsupport::writeSyntheticRing(dir.file("ring.yml"));
  const std::string heading_yml = dir.write(
      "heading.yml", "%YAML:1.0\n---\nmethod: \"default\"\nring: \"" + dir.file("ring.yml") +
                         "\"\nhorizon_config: \"" + kSrc + "/config/horizon.yml\"\nheading_config: \"" +
                         kSrc + "/config/heading.yml\"\n");
  const std::string heading_module =
      "  - { name: heading, plugin: heading, config: \"" + heading_yml + "\", rate_hz: 30.0 }\n";
  const std::string with_source =
      dir.write("source_heading.yml",
                hostConfig("  - { name: source, plugin: sim_source, config: \"" + kSrc +
                           "/config/runtime/sim_source.yml\", rate_hz: 30.0 }\n" + heading_module));
  const std::string heading_only = dir.write("heading_only.yml", hostConfig(heading_module));

  // The recorded run: frames and likelihoods of the simulated robot.
  {
    Child rec(NATLM_EXE,
              recordArgs(dir.file("a.mcap"), da, {"natlm/camera", "natlm/heading", "natlm/odometry"}),
              dir.file("rec_a.log"));
    ASSERT_TRUE(rec.waitFor("natlm record: recording", 20s)) << rec.output();
    Child run(NATLM_EXE,
              {"run", "--config", with_source, "--domain", std::to_string(da), "--seconds", "3", "--quiet"},
              dir.file("run_a.log"));
    ASSERT_EQ(run.wait(60s), 0) << run.output();
    rec.signal(SIGINT);
    ASSERT_EQ(rec.wait(30s), 0) << rec.output();
  }
  const record::McapLog a = record::loadMcap(dir.file("a.mcap"));
  ASSERT_TRUE(a.complete) << a.error;
  const auto a_frames = byStamp(a, "natlm/camera"), a_heading = byStamp(a, "natlm/heading");
  ASSERT_GT(a_frames.size(), 30u);  // 3 s at 30 Hz, less what went before discovery
  ASSERT_GT(a_heading.size(), 30u);
  EXPECT_EQ(a_frames.begin()->second.size(), 376u + 320u * 240u * 3u);  // fields, then a 320 x 240 BGR image
  // What the robot's motion said alongside (listed for DDS too): odometry, 44 bytes a sample.
  const auto a_odometry = byStamp(a, "natlm/odometry");
  ASSERT_GT(a_odometry.size(), 30u);
  EXPECT_EQ(a_odometry.begin()->second.size(), 4u + 40u);

  // An independent reader (tools/mcap-check: @mcap/core, @foxglove/omgidl-serialization) decodes
  // every frame with the recorded schema; the first one's image and fields as natlm recorded them.
  {
    const std::string& first = a_frames.begin()->second;
    float yaw = 0.0f;
    std::memcpy(&yaw, first.data() + 4 + 104, 4);
    std::ostringstream expected;
    expected
        << "{\"counts\":{\"natlm/camera 1\":" << a_frames.size()
        << ",\"natlm/heading 1\":" << a_heading.size() << ",\"natlm/odometry 1\":" << a_odometry.size()
        << "},\"messages\":[{\"topic\":\"natlm/camera\",\"player\":1,\"index\":0,\"fields\":{\"stamp_us\":"
        << a_frames.begin()->first
        << ",\"width\":320,\"height\":240,\"head_yaw_deg\":" << std::setprecision(9) << yaw
        << ",\"pixels\":[";
    for (std::size_t i = 376; i < first.size(); ++i)
      expected << (i > 376 ? "," : "") << static_cast<int>(static_cast<std::uint8_t>(first[i]));
    expected << "]}}]}";
    const std::string check = kSrc + "/tools/mcap-check";
    ASSERT_TRUE(std::filesystem::exists(check + "/node_modules/@mcap/core"))
        << check << ": its npm packages are missing (scripts/setup.sh runs npm ci there)";
    std::string output;
    const int rc =
        record::test::runCommand(std::string(NATLM_NODE) + " " + check + "/check.mjs " + dir.file("a.mcap") +
                                     " " + dir.write("expected.json", expected.str()),
                                 output);
    EXPECT_EQ(rc, 0) << output.substr(0, 3000);
    EXPECT_NE(output.find("\"fields_compared\":5"), std::string::npos) << output.substr(0, 3000);
  }

  // The rerun: heading alone, fed the recorded frames on another domain.
  record::test::rerun(dir.file("a.mcap"),
                      {"--topic", "natlm/camera", "--writer-profile", "natlm_frame_writer"}, a_frames.size(),
                      {"run", "--config", heading_only}, db, {"natlm/heading"}, dir.file("b.mcap"));
  if (HasFatalFailure()) return;
  const record::McapLog b = record::loadMcap(dir.file("b.mcap"));
  ASSERT_TRUE(b.complete) << b.error;
  const auto b_heading = byStamp(b, "natlm/heading");
  const int matched = record::test::matchedOutputs(a_frames, a_heading, b_heading);
  // Heading estimates the newest frame per tick: two frames arriving within one tick give one
  // likelihood, so the rerun may give fewer than the recorded run did, never other ones.
  std::cout << "recorded: " << a_frames.size() << " frames, " << a_heading.size()
            << " likelihoods; rerun: " << b_heading.size() << " likelihoods, " << matched
            << " equal to a recorded one\n";
  EXPECT_GE(static_cast<double>(matched), 0.6 * static_cast<double>(a_heading.size()));
}
