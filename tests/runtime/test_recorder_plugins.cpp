// The recording plugins end to end. ring_recorder: camera frames of a made-up surroundings with the
// robot's pose as it turns on the centre spot; frames without a fresh pose, off the centre spot or too
// close to a kept heading are not used; once nine frames cover the circle the ring is written (and
// the frames as a dataset), and it holds the surroundings' colours. frame_recorder: one frame per
// period into a dataset.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "natlm/core/config.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/ring/ring.hpp"
#include "natlm/runtime/plugin_library.hpp"
#include "scratch.hpp"

using namespace natlm;
namespace fs = std::filesystem;

namespace {
constexpr int kW = 320, kH = 240;
constexpr double kFx = 299.0, kCx = 159.5, kRadToDeg = 57.29577951308232;

// The surroundings: 24 bands of 15 degrees, each its own BGR colour; the floor below the horizon.
std::array<std::uint8_t, 3> colourAt(double bearing_deg) {
  const int k = static_cast<int>(std::floor(std::fmod(bearing_deg + 720.0, 360.0) / 15.0)) % 24;
  return {static_cast<std::uint8_t>(40 + (k * 53) % 170), static_cast<std::uint8_t>(40 + (k * 97) % 170),
          static_cast<std::uint8_t>(40 + (k * 31) % 170)};
}

std::vector<std::uint8_t> imageAt(double heading_deg) {
  std::vector<std::uint8_t> img(static_cast<std::size_t>(kW * kH * 3));
  for (int u = 0; u < kW; ++u) {
    const auto c = colourAt(heading_deg + std::atan2(kCx - u, kFx) * kRadToDeg);
    for (int v = 0; v < kH; ++v)
      for (int q = 0; q < 3; ++q)
        img[static_cast<std::size_t>((v * kW + u) * 3 + q)] = c[static_cast<std::size_t>(q)];
  }
  return img;
}

PoseHypotheses poseAt(double x, double theta_deg, std::int64_t stamp_us) {
  PoseHypotheses p;
  p.stamp_us = stamp_us;
  p.player = 1;
  p.n = 1;
  p.hypotheses[0].weight = 1.0f;
  p.hypotheses[0].x_m = static_cast<float>(x);
  p.hypotheses[0].theta_deg = static_cast<float>(theta_deg);
  return p;
}

// A level frame of `img` (kW x kH, BGR) taken at `stamp_us`.
CameraFrame frameOf(const std::vector<std::uint8_t>& img, std::int64_t stamp_us, float head_yaw_deg = 0.0f) {
  CameraFrame f;
  f.head_yaw_deg = head_yaw_deg;
  f.stamp_us = stamp_us;
  f.player = 1;
  f.image = ImageView{img.data(), kW, kH, static_cast<std::size_t>(kW * 3), PixelFormat::kBgr8};
  f.horizon = HorizonLine{0.0, 119.5, 319.0, 119.5};
  f.intrinsics = CameraIntrinsics{kW, kH, kFx, kFx, kCx, 119.5, 0.5};
  return f;
}

std::size_t linesIn(const fs::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

// An empty folder for one test.
fs::path freshDir(const std::string& name) {
  return natlm::testsupport::testScratch(name).path();
}

// The plugin `name` loaded with `keys` as its config, written to dir/<name>.yml.
runtime::LoadedModule loadPlugin(const std::string& name, const fs::path& dir, const std::string& keys) {
  const fs::path cfg = dir / (name + ".yml");
  std::ofstream(cfg) << "%YAML:1.0\n---\n" << keys;
  return runtime::createModule(name, {NATLM_PLUGIN_DIR}, Config::load(cfg.string()));
}

// ring_recorder's keys: the shipped sampler and ring configs, 10-degree steps, 0.1 s, 0.3 m.
std::string ringRecorderKeys(const std::string& out_and_dir) {
  return out_and_dir + "horizon_config: " + NATLM_SOURCE_DIR +
         "/config/horizon.yml\nring_config: " + NATLM_SOURCE_DIR +
         "/config/ring.yml\nmin_step_deg: 10.0\nmax_pose_age_s: 0.1\n" + "max_centre_distance_m: 0.3\n";
}
}  // namespace

TEST(RingRecorderPlugin, TurnsFramesAndPosesIntoARing) {
  const fs::path dir = freshDir("ring_recorder_plugin");
  auto loaded = loadPlugin("ring_recorder", dir, ringRecorderKeys("out: ring.yml\nrecord_dir: recording\n"));
  ASSERT_TRUE(loaded.module);
  EXPECT_EQ(loaded.module->info().name, "ring_recorder");
  InProcessBus bus(VerifyContext{0, 0, 0, 0xFEu});
  loaded.module->connect(bus);
  std::int64_t t = 1'000'000;
  auto frame = [&](const std::vector<std::uint8_t>& img, float head_yaw_deg = 0.0f) {
    bus.publish("natlm/camera", frameOf(img, t, head_yaw_deg));
    loaded.module->tick(bus, t);
    t += 33'000;
  };
  const double half = std::atan2(kCx, kFx) * kRadToDeg;
  // No pose yet, then a pose off the centre spot, then one too old: no frame is used (a used one, at
  // 200 degrees, would be a tenth row in the recording).
  const auto off = imageAt(200.0);
  frame(off);
  bus.publish("natlm/pose", poseAt(1.0, 200.0, t));
  frame(off);
  bus.publish("natlm/pose", poseAt(0.0, 200.0, t - 200'000));
  frame(off);
  EXPECT_FALSE(fs::exists(dir / "recording"));
  // On the centre spot: nine headings 40 degrees apart cover the circle, a tenth 3 degrees from the
  // first is skipped; the ring is written at the tick after the ninth frame. The head turns too: the
  // optical axis is the body's heading (the pose) plus the head's yaw (the frame's).
  for (int i = 0; i < 10; ++i) {
    const double h = i == 9 ? 3.0 - half : 40.0 * i - half;
    const double yaw = 30.0 * (i % 3 - 1);
    const auto img = imageAt(h);
    bus.publish("natlm/pose", poseAt(0.0, std::fmod(h - yaw + 720.0, 360.0), t));
    if (i == 8) {
      EXPECT_FALSE(fs::exists(dir / "ring.yml"));
    }
    frame(img, static_cast<float>(yaw));
  }
  ASSERT_TRUE(fs::exists(dir / "ring.yml"));
  EXPECT_EQ(linesIn(dir / "recording" / "ring_frames.csv"), 1u + 9u);  // header + nine frames
  const dataset::Dataset rec = dataset::loadDataset((dir / "recording").string());
  EXPECT_EQ(rec.ring_frames.size(), 9u);
  const ring::Ring ring = ring::loadRing((dir / "ring.yml").string());
  EXPECT_EQ(ring.bins, 1440);
  for (int k = 0; k < ring.bins; ++k) ASSERT_TRUE(ring.valid(k)) << "gap at bin " << k;
  // Mid-band bearings carry their band's colour (BGR -> the ring's Y within a few levels).
  for (double b : {7.5, 97.5, 187.5, 277.5}) {
    const auto c = colourAt(b);
    const double y = 0.114 * c[0] + 0.587 * c[1] + 0.299 * c[2];
    EXPECT_NEAR(ring.y[ring.at(ring.rows / 2, static_cast<int>(b / ring.resolution_deg))], y, 4.0) << b;
  }
  // (the bus, declared after the module, goes first: its callbacks point into the plugin)
  fs::remove_all(dir);
}

TEST(RingRecorderPlugin, AnUnwritableRingPathDoesNotLoseTheCalibration) {
  // `out` in a folder that does not exist: the ring goes to the temporary folder instead.
  const fs::path dir = freshDir("ring_recorder_lost");
  auto loaded = loadPlugin("ring_recorder", dir, ringRecorderKeys("out: no/such/folder/ring.yml\n"));
  ASSERT_TRUE(loaded.module);
  InProcessBus bus(VerifyContext{0, 0, 0, 0xFEu});
  loaded.module->connect(bus);
  const char* before = std::getenv("TMPDIR");
  const std::string tmpdir = before ? before : "";
  ::setenv("TMPDIR", dir.c_str(), 1);  // (where temp_directory_path() points)
  const double half = std::atan2(kCx, kFx) * kRadToDeg;
  std::int64_t t = 1'000'000;
  for (int i = 0; i < 9; ++i, t += 33'000) {
    const double h = std::fmod(40.0 * i - half + 360.0, 360.0);
    const auto img = imageAt(h);
    bus.publish("natlm/pose", poseAt(0.0, h, t));
    bus.publish("natlm/camera", frameOf(img, t));
    EXPECT_NO_THROW(loaded.module->tick(bus, t));
  }
  if (before)
    ::setenv("TMPDIR", tmpdir.c_str(), 1);
  else
    ::unsetenv("TMPDIR");
  ASSERT_TRUE(fs::exists(dir / "natlm_ring_recovered.yml"));
  EXPECT_EQ(ring::loadRing((dir / "natlm_ring_recovered.yml").string()).bins, 1440);
  // (the bus, declared after the module, goes first: its callbacks point into the plugin)
  fs::remove_all(dir);
}

TEST(FrameRecorderPlugin, WritesOneFramePerPeriodUpToItsLimit) {
  // Three seconds of 30 Hz frames, one per second, at most two: frames 0 and 30 are written, with
  // their horizon; a frame of another size is refused and the next one written.
  const fs::path dir = freshDir("frame_recorder");
  auto loaded = loadPlugin("frame_recorder", dir, "dir: frames\nperiod_s: 1.0\nmax_frames: 2\n");
  ASSERT_TRUE(loaded.module);
  InProcessBus bus(VerifyContext{0, 0, 0, 0xFEu});
  loaded.module->connect(bus);
  const auto img = imageAt(30.0);
  const std::vector<std::uint8_t> small(160 * 120 * 3, 90);
  for (int i = 0; i < 90; ++i) {
    CameraFrame f = frameOf(img, 1'000'000 + i * 33'334);
    if (i == 30)  // the second one due: of the wrong size, so frame 31 is written
      f.image = ImageView{small.data(), 160, 120, 480, PixelFormat::kBgr8};
    f.horizon = HorizonLine{0.0, 100.0 + i, 319.0, 100.0 + i};
    bus.publish("natlm/camera", f);
    loaded.module->tick(bus, f.stamp_us);
  }
  const dataset::Dataset ds = dataset::loadDataset((dir / "frames").string());
  ASSERT_EQ(ds.frames.size(), 2u);
  EXPECT_DOUBLE_EQ(ds.frames[0].horizon.v0, 100.0);
  EXPECT_DOUBLE_EQ(ds.frames[1].horizon.v0, 131.0);
  EXPECT_FALSE(ds.frames[1].centre_heading_deg.has_value());
  // (the bus, declared after the module, goes first: its callbacks point into the plugin)
  fs::remove_all(dir);
}
