// Units of natlm demo: the child process wrapper, the filter module's input rules, the pose
// conversion, the perception band, the config's missing-key error and the domain ids.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/demo/child_process.hpp"
#include "natlm/demo/demo_params.hpp"
#include "natlm/demo/filter_module.hpp"
#include "natlm/demo/perception_module.hpp"
#include "natlm/demo/robot_process.hpp"
#include "natlm/mhkf/params.hpp"
#include "natlm/sim/world.hpp"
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

mhkf::MhkfParams filterParams() {
  return mhkf::loadParams(Config::load(std::string(NATLM_SOURCE_DIR) + "/config/mhkf.yml"));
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

TEST(FilterModule, TakesOnlyItsOwnPlayersHeading) {
  FilterModule f(filterParams(), 2, 360, false);
  InProcessBus bus;
  f.connect(bus);
  HeadingLikelihood h;
  h.p.assign(360, 1.0f / 360.0f);
  h.stamp_us = kStampOffsetUs;
  h.player = 3;  // a teammate's
  bus.publish("natlm/heading", h);
  f.setInputs({}, {}, false);
  f.tick(bus, kStampOffsetUs);
  EXPECT_EQ(f.foreignHeadings(), 1u);
  EXPECT_EQ(f.headingUpdates(), 0u);
  h.player = 2;
  h.p.assign(90, 1.0f / 90.0f);  // wrong bin count: the bus's verify() drops it before the filter
  bus.publish("natlm/heading", h);
  f.tick(bus, kStampOffsetUs + 33333);
  EXPECT_EQ(bus.stats("natlm/heading").dropped_invalid, 1u);
  EXPECT_EQ(f.headingUpdates(), 0u);
  h.p.assign(360, 1.0f / 360.0f);
  h.confidence = 0.25f;
  bus.publish("natlm/heading", h);
  f.tick(bus, kStampOffsetUs + 66666);
  EXPECT_EQ(f.headingUpdates(), 1u);
  EXPECT_FLOAT_EQ(f.lastConfidence(), 0.25f);
}

TEST(FilterModule, PoseConversionKeepsValuesAndVerifies) {
  mhkf::PoseHypotheses in;
  in.stamp_us = 5'000'000;
  in.player = 4;
  in.count = 2;
  in.h[0] = {0.75f, 1.5f, -2.0f, 350.0f, {0.01f, 0.0f, 0.1f, 0.02f, 0.0f, 4.0f}};
  in.h[1] = {0.25f, -1.5f, 2.0f, 170.0f, {0.01f, 0.0f, 0.1f, 0.02f, 0.0f, 4.0f}};
  PoseHypotheses out;
  toBusPose(in, out);
  EXPECT_EQ(out.n, 2);
  EXPECT_EQ(out.player, 4);
  EXPECT_EQ(out.stamp_us, 5'000'000);
  EXPECT_FLOAT_EQ(out.hypotheses[1].x_m, -1.5f);
  EXPECT_FLOAT_EQ(out.hypotheses[0].theta_deg, 350.0f);
  EXPECT_FLOAT_EQ(out.hypotheses[0].cov[5], 4.0f);
  EXPECT_EQ(verify(out, VerifyContext{}), nullptr);
}

TEST(PerceptionModule, RendersOnlyTheBandAroundTheKinematicHorizon) {
  const std::string cfg = std::string(NATLM_SOURCE_DIR) + "/config";
  const sim::World world = sim::presetWorld("lab", cfg);
  sim::SimParams sp = sim::loadSimParams(cfg + "/sim/sim.yml");
  sp.horizon.pitch_sigma_deg = 0.0;  // the kinematic horizon is then the true one: v = cy for a level camera
  sp.horizon.roll_sigma_deg = 0.0;
  PerceptionModule m(world, sp, 1, 20.0, 7);
  InProcessBus bus;
  int frames = 0;
  double v0 = -1;
  float yaw = 0.0f;
  std::array<bool, 3> lit{};  // row 0, row cy, last row: any non-black pixel
  bus.subscribe<CameraFrame>("natlm/camera", [&](const CameraFrame& f) {
    ++frames;
    v0 = f.horizon.v0;
    yaw = f.head_yaw_deg;
    EXPECT_EQ(f.player, 1);
    const int rows[3] = {0, f.image.height / 2, f.image.height - 1};
    for (int i = 0; i < 3; ++i)
      for (int u = 0; u < f.image.width * 3; ++u)
        if (f.image.data[static_cast<std::size_t>(rows[i]) * f.image.stride + static_cast<std::size_t>(u)] != 0)
          lit[static_cast<std::size_t>(i)] = true;
  });
  sim::RobotPose pose;
  pose.x_m = 1.0;
  pose.heading_deg = 30.0;
  m.setPose(pose, 25.0, {});
  m.tick(bus, kStampOffsetUs);
  m.tick(bus, kStampOffsetUs + 1);  // no new pose: nothing published
  ASSERT_EQ(frames, 1);
  EXPECT_NEAR(v0, sp.camera.intr.cy, 1e-6);
  EXPECT_FLOAT_EQ(yaw, 25.0f);  // the head's yaw, as kinematics reports it
  EXPECT_FALSE(lit[0]);  // 120 rows above the horizon: outside the +-21-row band
  EXPECT_TRUE(lit[1]);
  EXPECT_FALSE(lit[2]);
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
    EXPECT_NE(std::string(e.what()).find("linger_s"), std::string::npos) << e.what();
  }
  const DemoParams p = DemoParams::load(src.string());  // the shipped file is complete
  EXPECT_TRUE(fs::path(p.filter_config).is_absolute());
  EXPECT_TRUE(fs::exists(p.team_profile_file));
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
    EXPECT_NE(std::string(e.what()).find("none, truth, map or floor"), std::string::npos) << e.what();
  }
  try {
    DemoParams::load(variant(""));
    ADD_FAILURE() << "no error for a missing ring.distances";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("distances"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(DomainBase, StaysInTheDdsRangeForSevenRobots) {
  for (long pid = 0; pid < 5000; pid += 7) {
    const int b = domainBaseFor(pid);
    EXPECT_GE(b, 0);
    EXPECT_LE(b + 7, 232);
  }
  EXPECT_NE(domainBaseFor(100), domainBaseFor(101));
}
