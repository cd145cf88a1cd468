// A simulated dataset reads back through the project's own reader with the values written.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "natlm/core/angles.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/sim/dataset_writer.hpp"
#include "natlm/sim/ground_truth.hpp"
#include "natlm/sim/match.hpp"
#include "sim_fixtures.hpp"

namespace natlm::sim {
namespace {

TEST(SimDataset, FramesDatasetReadsBack) {
  const std::string dir = test::tempDir("frames");
  const World w = randomWorld(3);
  const SimParams p = test::smallParams();
  FramesOptions o;
  o.seed = 4, o.frames = 6, o.name = "unit";
  int calls = 0;
  o.on_frame = [&] { ++calls; };
  writeFramesDataset(w, p, o, dir);
  EXPECT_EQ(calls, 6);
  const dataset::Dataset ds = dataset::loadDataset(dir);
  EXPECT_TRUE(ds.row_errors.empty());
  EXPECT_EQ(ds.name, "unit");
  EXPECT_EQ(ds.camera.width, 160);
  EXPECT_NEAR(ds.camera.fx, p.camera.intr.fx, 1e-4);
  EXPECT_NEAR(ds.camera.cy, 59.5, 1e-9);
  ASSERT_EQ(ds.ring_frames.size(), 9u);
  const double half = p.camera.hfovDeg() / 2;  // 28.15
  for (std::size_t i = 0; i < 9; ++i) {
    const auto& r = ds.ring_frames[i];
    EXPECT_NEAR(r.heading_deg, wrap360(40.0 * static_cast<double>(i) - half), 1e-3) << i;
    EXPECT_NEAR(r.horizon.v0, 59.5, 1e-9);
    EXPECT_NEAR(r.horizon.v1, 59.5, 1e-9);
    EXPECT_EQ(r.x_m, 0.0);
    EXPECT_EQ(dataset::loadImage(ds, r.image, r.line, "ring_frames.csv").cols, 160);
  }
  ASSERT_EQ(ds.frames.size(), 6u);
  const StaticWorld truth(w);
  for (const auto& f : ds.frames) {
    ASSERT_TRUE(f.truth && f.centre_heading_deg);
    EXPECT_LE(std::fabs(f.truth->x_m), 4.5);
    EXPECT_LE(std::fabs(f.truth->roll_deg), 5.0);
    EXPECT_GE(f.truth->pitch_deg, -3.0);
    EXPECT_LE(f.truth->pitch_deg, 18.0);
    // The written centre-heading is the truth of the written pose (to the 3-decimal rounding).
    RobotPose pose;
    pose.x_m = f.truth->x_m, pose.y_m = f.truth->y_m, pose.heading_deg = f.truth->heading_deg;
    pose.height_m = 0.5;
    EXPECT_LT(angularDistance(truth.centreHeading(pose), *f.centre_heading_deg), 0.2) << f.image;
    // The kinematic horizon is near the true one: 0.7 deg sigma, so well within 5 deg of pitch.
    const double true_mid = 59.5 - p.camera.intr.fy * std::tan(f.truth->pitch_deg * kRadPerDeg);
    EXPECT_LT(std::fabs((f.horizon.v0 + f.horizon.v1) / 2 - true_mid),
              p.camera.intr.fy * std::tan(5 * kRadPerDeg));
    EXPECT_EQ(dataset::loadImage(ds, f.image, f.line, "frames.csv").rows, 120);
  }
}

// A fixed horizon error moves every kinematic horizon by that pitch (random signs: either way) and
// leaves the images and the truth alone; on the calibration frames only when asked.
TEST(SimDataset, FixedHorizonOffsetMovesOnlyTheKinematicLine) {
  const World w = randomWorld(3);
  SimParams p = test::smallParams();
  p.horizon.pitch_sigma_deg = p.horizon.roll_sigma_deg = 0.0;
  FramesOptions o;
  o.seed = 4, o.frames = 8, o.name = "unit";
  const std::string d0 = test::tempDir("offset0"), d1 = test::tempDir("offset3"),
                    d2 = test::tempDir("offset3r");
  writeFramesDataset(w, p, o, d0);
  p.horizon.pitch_offset_deg = 3.0;
  writeFramesDataset(w, p, o, d1);
  p.horizon.offset_random_sign = true;
  p.horizon.on_ring_frames = true;
  writeFramesDataset(w, p, o, d2);
  const dataset::Dataset a = dataset::loadDataset(d0), b = dataset::loadDataset(d1),
                         c = dataset::loadDataset(d2);
  ASSERT_EQ(a.frames.size(), 8u);
  ASSERT_EQ(b.frames.size(), 8u);
  ASSERT_EQ(c.frames.size(), 8u);
  auto mid = [](const dataset::FrameRecord& f) { return (f.horizon.v0 + f.horizon.v1) / 2; };
  int up = 0, down = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    const double pitch = a.frames[i].truth->pitch_deg * kRadPerDeg, e = 3.0 * kRadPerDeg;
    const double shift = p.camera.intr.fy * (std::tan(pitch + e) - std::tan(pitch));  // (roll: cos ~ 1)
    EXPECT_NEAR(mid(a.frames[i]) - mid(b.frames[i]), shift, 0.05 * shift) << i;  // looks further down: up
    const double dc = mid(a.frames[i]) - mid(c.frames[i]);
    EXPECT_GT(std::fabs(dc), 0.9 * shift) << i;
    (dc > 0 ? up : down)++;
    EXPECT_EQ(a.frames[i].centre_heading_deg, c.frames[i].centre_heading_deg);
    EXPECT_EQ(a.frames[i].truth->pitch_deg, c.frames[i].truth->pitch_deg);
  }
  EXPECT_GT(up, 0);
  EXPECT_GT(down, 0);
  // The images are the same; the calibration frames' lines move only with on_ring_frames.
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(d0 + "/" + a.frames[5].image), bytes(d2 + "/" + c.frames[5].image));
  for (std::size_t i = 0; i < a.ring_frames.size(); ++i) {
    EXPECT_EQ(a.ring_frames[i].horizon.v0, b.ring_frames[i].horizon.v0);
    EXPECT_GT(std::fabs(a.ring_frames[i].horizon.v0 - c.ring_frames[i].horizon.v0), 1.0);
  }
}

// Bare walls and rows of identical segments (the hall style) come from draws of their own: a world
// without them is the one it was before they existed.
TEST(SimDataset, HallWorldsHaveBareWallsAndRowsOfCopies) {
  RandomWorldParams plain = randomWorldStyle("lab"), with = plain;
  with.repeat_wall_probability = 1.0;
  const World a = randomWorld(5, plain), b = randomWorld(5, with);
  EXPECT_EQ(a.objects.size(), b.objects.size());
  int copies = 0;
  for (const auto& s : b.segments) copies += s.name.find("_copy_") != std::string::npos;
  EXPECT_GE(copies, 8);  // (at least two per wall)
  with.repeat_wall_probability = 0.0;
  with.blank_wall_probability = 1.0;
  EXPECT_TRUE(randomWorld(5, with).segments.empty());
  EXPECT_EQ(randomWorld(5, plain).segments.size(), a.segments.size());
  const World hall = randomWorld(52, randomWorldStyle("hall"));
  EXPECT_FALSE(hall.segments.empty());
  EXPECT_THROW((void)randomWorldStyle("stadium"), natlm::ConfigError);
}

TEST(SimDataset, MatchDatasetReadsBack) {
  const std::string dir = test::tempDir("match");
  const World w = randomWorld(3);
  SimParams p = test::smallParams();
  p.match.head_scan_deg = 30.0;  // written as the head_yaw_deg column
  MatchOptions o;
  o.seed = 2, o.robots = 2, o.seconds = 4.0, o.images = true, o.image_stride = 30;
  const MatchSummary s = writeMatchDataset(w, p, o, dir);
  EXPECT_EQ(s.rows, 2u * 120u);
  EXPECT_EQ(s.images, 2u * 4u);  // rows 0, 30, 60, 90 of each robot
  const dataset::Dataset ds = dataset::loadDataset(dir);
  EXPECT_TRUE(ds.row_errors.empty());
  EXPECT_EQ(ds.ring_frames.size(), 9u);
  EXPECT_TRUE(ds.frames.empty());
  ASSERT_EQ(ds.sequence.size(), 240u);
  EXPECT_EQ(ds.observations.size(), s.observations);
  int with_image = 0;
  double widest_yaw = 0.0;
  for (const auto& r : ds.sequence) {
    ASSERT_TRUE(r.x_m && r.centre_heading_deg);
    EXPECT_LE(std::fabs(r.head_yaw_deg), 30.0005);
    widest_yaw = std::max(widest_yaw, std::fabs(r.head_yaw_deg));
    if (r.image) {
      ++with_image;
      EXPECT_EQ(dataset::loadImage(ds, *r.image, r.line, "sequence.csv").cols, 160);
    } else {
      EXPECT_TRUE(r.occluders.empty());  // the detector's boxes only on rows with a frame
    }
    for (const ImageBox& b : r.occluders) EXPECT_LE(b.u1, 159.0f);
  }
  EXPECT_EQ(with_image, 8);
  EXPECT_GT(widest_yaw, 20.0);
  EXPECT_EQ(ds.sequence[1].robot, 2);
  EXPECT_NEAR(ds.sequence[2].t_s, 1.0 / 30.0, 1e-3);
}

TEST(SimDataset, PresetsLoadAndDiffer) {
  const std::string cfg = std::string(NATLM_SOURCE_DIR) + "/config";
  const World lab = presetWorld("lab", cfg), blank = presetWorld("blank", cfg),
              venue = presetWorld("venue", cfg);
  const World open = presetWorld("lab-uncluttered", cfg);
  EXPECT_EQ(lab.name, "lab");
  EXPECT_GT(lab.segments.size() + lab.objects.size(), open.segments.size() + open.objects.size());
  EXPECT_LE(blank.segments.size(), 4u);
  EXPECT_GE(venue.dynamic.people_min, 1);
  EXPECT_GT(venue.room.x_max_m - venue.room.x_min_m, lab.room.x_max_m - lab.room.x_min_m - 1e-9);
  EXPECT_NO_THROW((void)loadSimParams(defaultSimParamsPath(cfg)));
}

}  // namespace
}  // namespace natlm::sim
