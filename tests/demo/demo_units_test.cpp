// Units of natlm demo: the child process wrapper, the config's missing-key error, the robot config
// with the run's values, and the domain ids.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>
#include <tuple>
#include <vector>

#include "natlm/core/atomic_file.hpp"
#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/demo/child_process.hpp"
#include "natlm/demo/demo_params.hpp"
#include "natlm/demo/demo_plots.hpp"
#include "natlm/demo/demo_report.hpp"
#include "natlm/demo/robot_firmware.hpp"
#include "natlm/demo/robot_process.hpp"
#include "natlm/demo/survey.hpp"
#include "natlm/landmarks/landmark_map_io.hpp"
#include "refusals.hpp"
#include "scratch.hpp"

using namespace natlm;
using namespace natlm::demo;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> drain(ChildProcess& p) {
  std::vector<std::string> lines;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < end) {
    const bool open = p.readLines(lines);
    if (!open && p.poll()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return lines;
}

}  // namespace

TEST(ChildProcess, ReadsLinesAndExitCode) {
  ChildProcess p("/bin/sh", {"-c", "echo first; printf 'second\\nthird'; exit 3"}, "");
  const auto lines = drain(p);
  ASSERT_TRUE(p.exited());
  EXPECT_EQ(p.exitCode(), 3);
  ASSERT_EQ(lines.size(), 3u);  // the last line has no newline: delivered at EOF
  EXPECT_EQ(lines[0], "first");
  EXPECT_EQ(lines[2], "third");
}

TEST(ChildProcess, StopEndsAChildThatWouldRunOn) {
  ChildProcess p("/bin/sleep", {"30"}, "");
  const auto t0 = std::chrono::steady_clock::now();
  p.stop(2000);
  EXPECT_TRUE(p.exited());
  EXPECT_EQ(p.exitCode(), 128 + SIGTERM);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

TEST(ChildProcess, MissingExecutableExits127) {
  ChildProcess p("/nonexistent/natlm", {}, "");
  drain(p);
  EXPECT_EQ(p.exitCode(), 127);
}

TEST(DemoParams, MissingKeyIsNamed) {
  const fs::path src = fs::path(NATLM_SOURCE_DIR) / "config/demo/demo.yml";
  const natlm::testsupport::ScratchDir scratch;
  const fs::path dir = scratch.path();
  std::ifstream in(src);
  std::ofstream out(dir / "demo.yml");
  std::string line;
  while (std::getline(in, line))
    if (line.find("linger_s") == std::string::npos) out << line << "\n";
  out.close();
  try {
    DemoParams::load((dir / "demo.yml").string());
    ADD_FAILURE() << "no error for a missing key";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("linger_s"), std::string::npos) << e.what();
  }
  const DemoParams p = DemoParams::load(src.string());  // the shipped file is complete
  EXPECT_TRUE(fs::path(p.robot_config).is_absolute());
  EXPECT_TRUE(fs::exists(p.robot_config));
  fs::remove_all(dir);
}

TEST(DemoParams, RingDistancesSwitchIsReadAndRequired) {
  const fs::path src = fs::path(NATLM_SOURCE_DIR) / "config/demo/demo.yml";
  const natlm::testsupport::ScratchDir scratch;
  const fs::path dir = scratch.path();
  // Copies the shipped file with the ring.distances value replaced (the key renamed when `value` is
  // empty: dropping it would leave the section empty, a YAML error rather than a missing key).
  auto variant = [&](const std::string& value) {
    std::ifstream in(src);
    std::ofstream out(dir / "demo.yml");
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("  distances:", 0) == 0) {
        out << (value.empty() ? "  distance_s: \"truth\"" : "  distances: " + value) << "\n";
      } else {
        out << line << "\n";
      }
    }
    return (dir / "demo.yml").string();
  };
  EXPECT_EQ(DemoParams::load(variant("\"none\"")).ring_source, RingSource::kNone);
  EXPECT_EQ(DemoParams::load(variant("\"truth\"")).ring_source, RingSource::kTruth);
  EXPECT_EQ(DemoParams::load(variant("\"map\"")).ring_source, RingSource::kMap);
  EXPECT_EQ(DemoParams::load(variant("\"floor\"")).ring_source, RingSource::kFloor);
  try {
    DemoParams::load(variant("\"survey\""));
    ADD_FAILURE() << "no error for an unknown ring.distances";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("none, truth, map or floor"), std::string::npos) << e.what();
  }
  try {
    DemoParams::load(variant(""));
    ADD_FAILURE() << "no error for a missing ring.distances";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("distances"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// Every robot runs the shipped robot config: its own player and domain, the run's match and ring.
TEST(RobotFirmware, TheRobotConfigGetsTheRunsValues) {
  const DemoParams p = DemoParams::load(std::string(NATLM_SOURCE_DIR) + "/config/demo/demo.yml");
  RobotRunValues v;
  v.robot = 2;
  v.robots = 3;
  v.seed = 17;
  v.world_file = "/run/world.yml";
  v.sim_params = "/run/sim.yml";
  v.ring = "/run/ring.yml";
  v.filter_ring = "";
  v.use_heading = false;
  v.pickup_signal = false;
  v.domain_base = 40;
  v.team_messages_per_game = 1080;
  runtime::HostConfig c = robotHostConfig(p, v);
  EXPECT_EQ(c.robot.player, 2);
  EXPECT_EQ(c.dds->domain_id, 42);
  EXPECT_EQ(c.team_dds->domain_id, 40);
  const auto& sim = moduleOf(c, "sim_source", p.robot_config);
  const Config source = runtime::loadWithOverrides(sim.config.string(), sim.overrides);
  EXPECT_EQ(source.integer("seed", 0, 1 << 30), 17);
  EXPECT_EQ(source.string("world"), "/run/world.yml");
  EXPECT_FALSE(source.boolean("pickup_signal"));
  EXPECT_TRUE(fs::exists(source.path("horizon_config")));  // its own relative paths still resolve
  const auto& mhkf = moduleOf(c, "mhkf", p.robot_config);
  EXPECT_FALSE(runtime::loadWithOverrides(mhkf.config.string(), mhkf.overrides).boolean("use_heading"));
  const auto& team = moduleOf(c, "team_summary", p.robot_config);
  EXPECT_EQ(runtime::loadWithOverrides(team.config.string(), team.overrides)
                .section("budget")
                .integer("team_messages_per_game", 1, 100000),
            1080);
  try {
    (void)runtime::applyOverrides("a: 1\nb:\n  c: 2\n", {{"b.d", "3"}}, "x.yml");
    ADD_FAILURE() << "an override of a key that is not written was accepted";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("'b.d'"), std::string::npos) << e.what();
  }
}

TEST(DomainBase, StaysInTheDdsRangeForSevenRobots) {
  for (long pid = 0; pid < 5000; pid += 7) {
    const int b = domainBaseFor(pid);
    EXPECT_GE(b, 0);
    EXPECT_LE(b + 7, 232);
  }
  EXPECT_NE(domainBaseFor(100), domainBaseFor(101));
}

TEST(DemoPlots, TheHeadingHeatMapHasATitleAxisLabelsAndAColourBar) {
  // Ten seconds of a 36-bin likelihood peaked at the truth, which turns 18 deg a second.
  const natlm::testsupport::ScratchDir scratch;
  {
    std::ofstream out(scratch.file("heading_r1.f32"), std::ios::binary);
    const std::int32_t bins = 36;
    out.write(reinterpret_cast<const char*>(&bins), sizeof bins);
    for (int k = 0; k < 100; ++k) {
      std::vector<float> rec(bins + 2, 0.001f);
      rec[0] = 0.1f * static_cast<float>(k);
      rec[1] = std::fmod(1.8f * static_cast<float>(k), 360.0f);
      rec[2 + static_cast<std::size_t>(rec[1] / 10.0f)] = 0.9f;
      out.write(reinterpret_cast<const char*>(rec.data()),
                static_cast<std::streamsize>(rec.size() * sizeof(float)));
    }
  }
  const cv::Mat img = renderHeadingHeatmap(scratch.file("heading_r1.f32"), 10.0);
  ASSERT_EQ(img.type(), CV_8UC3);
  auto inkIn = [&](const cv::Rect& r) {
    int n = 0;
    for (int y = r.y; y < r.br().y; ++y)
      for (int x = r.x; x < r.br().x; ++x) n += img.at<cv::Vec3b>(y, x) != cv::Vec3b(255, 255, 255);
    return n;
  };
  // Heat area 900 x 360 at (64, 52): title above, axis labels left and under, colour bar right.
  EXPECT_GT(inkIn(cv::Rect(0, 0, 500, 20)), 150) << "title";
  EXPECT_GT(inkIn(cv::Rect(64, 20, 300, 30)), 100) << "legend of the truth";
  EXPECT_GT(inkIn(cv::Rect(300, 52 + 360 + 20, 400, 20)), 60) << "x label";
  EXPECT_GT(inkIn(cv::Rect(0, 100, 36, 260)), 60) << "y label";
  std::set<std::tuple<int, int, int>> ramp;
  for (int y = 54; y < 52 + 358; ++y) {
    const cv::Vec3b p = img.at<cv::Vec3b>(y, 64 + 900 + 14 + 8);
    ramp.insert({p[0], p[1], p[2]});
  }
  EXPECT_GT(ramp.size(), 100u) << "colour bar";
  EXPECT_GT(inkIn(cv::Rect(64 + 900 + 34, 52, img.cols - 64 - 900 - 34, 360)), 150)
      << "colour bar values and label";
}

namespace {

/// Runs `write(path)` and expects a WriteError that names `path`.
template <class Write>
void expectWriteErrorNaming(const std::string& path, Write write) {
  try {
    write(path);
    ADD_FAILURE() << "writing " << path << " reported success";
  } catch (const WriteError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

std::string fileText(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

// The demo's files (summary JSON, survey map, landmark map) are written whole or not at all: a write
// that fails (a full device, a folder that does not exist) is a WriteError naming the file, and an
// old file of that name stays as it was.
TEST(DemoWriters, AFailedWriteNamesTheFileAndKeepsTheOldOne) {
  const natlm::testsupport::ScratchDir scratch;
  SurveyOutcome so;
  so.map.push_back(landmarks::Landmark{});
  so.poses.push_back({1.0, 2.0, 3.0});
  so.distance_m = {0.0f, 4.5f};
  RunReport rep;
  rep.name = "with heading";
  const auto survey = [&](const std::string& p) { writeSurveyMapCsv(p, so, 0.25); };
  const auto summary = [&](const std::string& p) { writeSummaryJson(p, rep, nullptr, 1, 8.0); };
  const auto lmap = [&](const std::string& p) { landmarks::saveLandmarkMap(so.map, p); };
  const std::string missing = (scratch.path() / "no-such-folder" / "x").string();
  if (fs::exists("/dev/full")) {
    expectWriteErrorNaming("/dev/full", survey);
    expectWriteErrorNaming("/dev/full", summary);
    expectWriteErrorNaming("/dev/full", lmap);
  }
  expectWriteErrorNaming(missing + ".csv", survey);
  expectWriteErrorNaming(missing + ".json", summary);
  expectWriteErrorNaming(missing + "_map.csv", lmap);
  // Written whole; written again over an old file, no temporary left beside it.
  const fs::path csv = scratch.path() / "survey_map.csv";
  { std::ofstream(csv) << "old\n"; }
  writeSurveyMapCsv(csv.string(), so, 0.25);
  const std::string text = fileText(csv);
  EXPECT_EQ(text.rfind("kind,a,b,c\n", 0), 0u) << text;
  EXPECT_NE(text.find("ring,0.25,4.5,0"), std::string::npos) << text;
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(scratch.path())) ++entries;
  EXPECT_EQ(entries, 1);
}
