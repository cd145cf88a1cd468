// A short `natlm demo` run end to end: separate robot processes over Fast DDS on loopback (a domain
// range of its own, from the pid), every child exits 0, samples flowed (team summaries sent and
// received, every robot's poses reached the parent), the summary JSON carries finite figures, and the
// filters use the centre-heading model the shipped ring.distances asks for.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "natlm/demo/demo_params.hpp"
#include "natlm/demo/robot_process.hpp"
#include "natlm/eval/json.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double finiteNumber(const natlm::eval::JsonValue& obj, const char* key) {
  const auto* v = obj.find(key);
  if (v == nullptr || !v->isNumber()) {
    ADD_FAILURE() << "summary has no number '" << key << "'";
    return NAN;
  }
  EXPECT_TRUE(std::isfinite(v->number())) << key;
  return v->number();
}

}  // namespace

TEST(DemoRun, ThreeRobotProcessesExchangeSamplesAndScore) {
  const natlm::testsupport::ScratchDir scratch;
  const fs::path dir = scratch.path() / "demo";
  // Domains of this test's own (208 .. 211), apart from the other demo tests' (tests/demo/*.sh: 168 ..
  // 203), so that the suite's demos running at once never meet.
  const int base = 208;
  const std::string cmd = std::string(NATLM_BINARY_DIR) + "/bin/natlm demo --robots 3 --seconds 8 --seed 2 --quiet" +
                          " --config-dir " + NATLM_SOURCE_DIR + "/config --out " + dir.string() + " --summary " +
                          (dir / "summary.json").string() + " --domain-base " + std::to_string(base) + " > " +
                          (dir.string() + ".out") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_EQ(rc, 0) << readAll(dir.string() + ".out");
  const natlm::eval::JsonValue s = natlm::eval::parseJson(readAll(dir / "summary.json"));
  ASSERT_TRUE(s.isObject());
  const double half = finiteNumber(s, "correct_half_pct");
  EXPECT_GE(half, 0.0);
  EXPECT_LE(half, 100.0);
  EXPECT_GE(finiteNumber(s, "median_position_error_m"), 0.0);
  EXPECT_GE(finiteNumber(s, "median_heading_error_deg"), 0.0);
  EXPECT_GT(finiteNumber(s, "team_messages"), 0.0);
  EXPECT_GT(finiteNumber(s, "team_messages_received"), 0.0);  // teammates heard each other over DDS
  // On the wire: the codec's 48 bytes sealed with a counter and a tag (team_auth.hpp), 72, within
  // the league's 128.
  EXPECT_EQ(finiteNumber(s, "max_team_payload_bytes"), 72.0);
  EXPECT_LE(finiteNumber(s, "max_team_payload_bytes"), 128.0);
  EXPECT_EQ(finiteNumber(s, "team_bytes"), 72.0 * finiteNumber(s, "team_messages"));
  ASSERT_NE(s.find("children_ok"), nullptr);
  EXPECT_TRUE(s.find("children_ok")->boolean());
  const auto* robots = s.find("robots");
  ASSERT_NE(robots, nullptr);
  ASSERT_EQ(robots->arraySize(), 3u);
  for (const auto& r : robots->array()) {
    EXPECT_EQ(finiteNumber(r, "exit_code"), 0.0);
    EXPECT_EQ(finiteNumber(r, "frames"), 240.0);  // 8 s at 30 Hz
    EXPECT_GT(finiteNumber(r, "poses_received"), 0.0);  // natlm/pose reached the parent over DDS
    EXPECT_GT(finiteNumber(r, "heading_updates"), 0.0);
  }
  // ring.distances truth gives the ring the dataset's surroundings.csv and map the survey's
  // distances; every filter then logs that its centre-heading model is the ring's table; none keeps
  // the configured constant.
  const natlm::demo::DemoParams shipped =
      natlm::demo::DemoParams::load(std::string(NATLM_SOURCE_DIR) + "/config/demo/demo.yml");
  const bool distances = shipped.ring_source != natlm::demo::RingSource::kNone;
  for (int r = 1; r <= 3; ++r) {
    const std::string log = readAll(dir / ("heading/robot_" + std::to_string(r) + ".log"));
    EXPECT_NE(log.find(distances ? "centre-heading model: the ring's distances" : "the ring knows no distances"),
              std::string::npos)
        << log;
  }
  // The survey before kick-off: every robot sent its views in <= 128-byte chunks, heard its
  // teammates', and the three built the same map with landmarks and ring distances near the truth.
  if (shipped.survey.enabled) {
    const auto* sv = s.find("survey");
    ASSERT_NE(sv, nullptr);
    ASSERT_TRUE(sv->isObject());
    EXPECT_EQ(finiteNumber(*sv, "robots"), 3.0);
    EXPECT_GT(finiteNumber(*sv, "messages"), 3.0);
    EXPECT_LE(finiteNumber(*sv, "max_payload_bytes"), 128.0);
    EXPECT_GT(finiteNumber(*sv, "received"), 0.0);
    EXPECT_EQ(finiteNumber(*sv, "rejected"), 0.0);
    EXPECT_GT(finiteNumber(*sv, "landmarks"), 5.0);
    EXPECT_LT(finiteNumber(*sv, "landmark_median_error_m"), 0.5);  // loose: the figure is 0.2
    EXPECT_GT(finiteNumber(*sv, "ring_coverage"), 0.1);
    EXPECT_LT(finiteNumber(*sv, "ring_median_error_m"), 1.0);
    ASSERT_NE(sv->find("map_agreed"), nullptr);
    EXPECT_TRUE(sv->find("map_agreed")->boolean());
  }
  for (const char* f : {"heading/poses_r1.jsonl", "heading/poses_r3.jsonl", "heading/paths.png", "heading/heading_r1.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  fs::remove_all(dir);
  fs::remove(dir.string() + ".out");
}
