// The simulated robot and person detector: a box where the robot stands in the image, none for what
// is behind the camera, hidden by a static object, out of range or missed; frames.csv carries them.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>

#include "natlm/dataset/dataset.hpp"
#include "natlm/sim/dataset_writer.hpp"
#include "natlm/sim/detector.hpp"
#include "natlm/sim/rng.hpp"
#include "sim_fixtures.hpp"

using namespace natlm;
using namespace natlm::sim;

namespace {
Occluder robotAt(double x, double y) {
  Occluder o;
  o.kind = Occluder::Kind::kRobot;
  o.x_m = x, o.y_m = y;
  return o;
}
}  // namespace

TEST(SimDetector, BoxesWhereTheRobotsStandAndNoneForWhatItCannotSee) {
  World w = test::emptyRoom(6.5, 5.0);
  const SimParams p = test::smallParams(320, 240);
  const StaticWorld truth(w);
  RobotPose pose;  // at the centre, level, looking along +x
  DetectorParams exact;
  exact.box_sigma_px = 0.0;
  exact.probability = 1.0;
  Rng rng(1);
  // 2 m ahead: centred on cx, as wide as the cylinder's tangents (radius 0.13 m), its foot 0.5 m
  // below the camera, its head 0.08 m above.
  auto boxes = detectOccluders(p.camera, pose, {robotAt(2.0, 0.0)}, truth, exact, rng);
  ASSERT_EQ(boxes.size(), 1u);
  const auto& k = p.camera.intr;
  EXPECT_NEAR(0.5 * (boxes[0].u0 + boxes[0].u1), k.cx, 0.5);
  EXPECT_NEAR(boxes[0].u1 - boxes[0].u0, 2.0 * k.fx * std::tan(std::asin(0.13 / 2.0)), 1.0);  // its tangents
  EXPECT_NEAR(boxes[0].v1, k.cy + k.fy * 0.5 / (2.0 - 0.13), 1.0);  // the rim's nearest foot point
  EXPECT_LT(boxes[0].v0, k.cy);                                     // its head above the horizon
  // A robot to the left sits left of the centre; nearest first.
  boxes = detectOccluders(p.camera, pose, {robotAt(4.0, 0.8), robotAt(2.0, 0.0)}, truth, exact, rng);
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_LT(boxes[1].u1, boxes[0].u0);
  // Behind the camera, beyond the range, or never reported: nothing.
  EXPECT_TRUE(detectOccluders(p.camera, pose, {robotAt(-2.0, 0.0)}, truth, exact, rng).empty());
  DetectorParams shortRange = exact;
  shortRange.range_max_m = 1.5;
  EXPECT_TRUE(detectOccluders(p.camera, pose, {robotAt(2.0, 0.0)}, truth, shortRange, rng).empty());
  DetectorParams blind = exact;
  blind.probability = 0.0;
  EXPECT_TRUE(detectOccluders(p.camera, pose, {robotAt(2.0, 0.0)}, truth, blind, rng).empty());
  // False boxes: none by default; with a rate of 2, two of them inside the image, with nothing there.
  DetectorParams noisy = exact;
  noisy.false_rate = 2.0;
  boxes = detectOccluders(p.camera, pose, {}, truth, noisy, rng);
  ASSERT_EQ(boxes.size(), 2u);
  for (const ImageBox& b : boxes) {
    EXPECT_GE(b.u0, 0.0f);
    EXPECT_LE(b.u1, static_cast<float>(k.width - 1));
    EXPECT_LE(b.v0, b.v1);
  }
  EXPECT_TRUE(detectOccluders(p.camera, pose, {}, truth, exact, rng).empty());
  // Hidden behind a static box between the camera and the robot.
  StaticObject wall;
  wall.shape = Shape::kBox, wall.x_m = 1.0, wall.y_m = 0.0, wall.size_x_m = 0.2, wall.size_y_m = 1.0;
  wall.height_m = 1.0;
  w.objects.push_back(wall);
  const StaticWorld walled(w);
  EXPECT_TRUE(detectOccluders(p.camera, pose, {robotAt(2.0, 0.0)}, walled, exact, rng).empty());
}

TEST(SimDetector, FramesCsvCarriesTheBoxesAndTheImagesStayTheSame) {
  const World w = randomWorld(3);
  SimParams p = test::smallParams();
  FramesOptions o;
  o.seed = 9, o.frames = 8, o.name = "boxes";
  const std::string with = test::tempDir("boxes_on"), without = test::tempDir("boxes_off");
  writeFramesDataset(w, p, o, with);
  p.detector.enabled = false;
  writeFramesDataset(w, p, o, without);
  const dataset::Dataset a = dataset::loadDataset(with), b = dataset::loadDataset(without);
  EXPECT_TRUE(a.row_errors.empty());
  ASSERT_EQ(a.frames.size(), b.frames.size());
  int boxes = 0;
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    EXPECT_TRUE(b.frames[i].occluders.empty());
    boxes += static_cast<int>(a.frames[i].occluders.size());
    for (const ImageBox& x : a.frames[i].occluders) {
      EXPECT_GE(x.u0, 0.0f);
      EXPECT_LE(x.u1, 159.0f);
    }
    // The detector draws from its own stream: the frames are the same either way.
    const cv::Mat ia = dataset::loadImage(a, a.frames[i].image, a.frames[i].line, "frames.csv");
    const cv::Mat ib = dataset::loadImage(b, b.frames[i].image, b.frames[i].line, "frames.csv");
    EXPECT_EQ(cv::norm(ia, ib, cv::NORM_INF), 0.0) << a.frames[i].image;
  }
  EXPECT_GT(boxes, 0);  // a random world has 2-5 robots on the field
  // Calibration frames: empty cells without people on them, boxes with (effects.ring_occluders).
  for (const auto& rf : a.ring_frames) EXPECT_TRUE(rf.occluders.empty()) << rf.image;
  p.detector.enabled = true;
  p.effects.ring_occluders = true;
  const std::string crowded = test::tempDir("boxes_ring");
  o.frames = 1;
  writeFramesDataset(w, p, o, crowded);
  const dataset::Dataset c = dataset::loadDataset(crowded);
  int ringBoxes = 0;
  for (const auto& rf : c.ring_frames) ringBoxes += static_cast<int>(rf.occluders.size());
  EXPECT_GT(ringBoxes, 0);
}
