// Sequence scoring on a hand-made sequence with one kidnap (hand-computed figures).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "fixture.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/eval/sequence_scoring.hpp"

namespace natlm::eval {
namespace {

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", x);
  return b;
}

std::string seqRow(double t, int robot, double odx, double x, double y, double h) {
  return num(t) + "," + std::to_string(robot) + ",,,,,," + num(odx) + ",0,0," + num(x) + "," + num(y) + "," +
         num(h) + ",\n";
}

PoseRecord pose(double t, int robot, double x, double y, double h) {
  PoseRecord p;
  p.t_s = std::stod(num(t));  // as a writer would print it
  p.robot = robot;
  p.x_m = x;
  p.y_m = y;
  p.heading_deg = h;
  return p;
}

// Robot 2 stands at (2, 1) facing 0 deg; at t = 5.0 s it is carried to (-2, -1) facing 180 deg.
// Its estimate stays at the old pose until t = 6.4 s and is right from 6.5 s on.
// Robot 3 has five rows and no estimates. Robot 4 walks along +y (heading 90) 0.6 m per row with
// odometry saying so: no kidnap (this needs the odometry rotated into the field frame).
struct Fixture {
  test::TempDir dir;
  dataset::Dataset ds;
  std::vector<PoseRecord> poses;
  Fixture() {
    std::string csv =
        "t_s,robot,image,u0,v0,u1,v1,odom_dx_m,odom_dy_m,odom_dtheta_deg,x,y,heading_deg,centre_heading_deg\n";
    for (int i = 0; i < 100; ++i) {
      const double t = 0.1 * i;
      const bool after = i >= 50;
      csv += seqRow(t, 2, 0.0, after ? -2.0 : 2.0, after ? -1.0 : 1.0, after ? 180.0 : 0.0);
      const bool right = i < 50 || i >= 65;
      poses.push_back(right ? pose(t, 2, after ? -2.0 : 2.0, after ? -1.0 : 1.0, after ? 180.0 : 0.0)
                            : pose(t, 2, 2.0, 1.0, 0.0));
    }
    for (int i = 0; i < 5; ++i) csv += seqRow(0.1 * i, 3, 0.0, 1.0, 1.0, 0.0);
    for (int i = 0; i < 5; ++i) {
      csv += seqRow(0.1 * i, 4, i ? 0.6 : 0.0, -1.0, -2.0 + 0.6 * i, 90.0);
      poses.push_back(pose(0.1 * i, 4, -1.0, -2.0 + 0.6 * i, 90.0));
    }
    poses.push_back(pose(1.0, 9, 0.0, 0.0, 0.0));  // no such robot in the sequence
    dir.write("dataset.yml", test::datasetYml(false, true));
    dir.write("sequence.csv", csv);
    ds = dataset::loadDataset(dir.str());
  }
};

TEST(SequenceScoring, OneKidnapHandComputed) {
  Fixture f;
  ASSERT_TRUE(f.ds.row_errors.empty()) << f.ds.row_errors.front();
  ASSERT_EQ(f.ds.sequence.size(), 110u);
  const SequenceScores s = scoreSequence(f.ds, f.poses);
  ASSERT_EQ(s.robots.size(), 3u);
  const RobotScores& r2 = s.robots[0];
  EXPECT_EQ(r2.robot, 2);
  EXPECT_EQ(r2.rows, 100u);
  EXPECT_EQ(r2.scored, 100u);
  EXPECT_EQ(r2.missing, 0u);
  // 15 rows (5.0 .. 6.4 s) are off by hypot(4, 2) and 180 deg, 85 are exact.
  EXPECT_NEAR(r2.position_median_m, 0.0, 1e-9);
  EXPECT_NEAR(r2.position_p95_m, std::hypot(4.0, 2.0), 1e-9);
  EXPECT_NEAR(r2.heading_median_deg, 0.0, 1e-9);
  EXPECT_NEAR(r2.heading_p95_deg, 180.0, 1e-9);
  EXPECT_DOUBLE_EQ(r2.correct_half_pct, 85.0);
  // Settled: 3.0 .. 9.9 s (70 rows) minus the recovery window 5.0 .. 6.4 s (15 rows).
  EXPECT_EQ(r2.settled, 55u);
  EXPECT_DOUBLE_EQ(r2.correct_half_settled_pct, 100.0);
  ASSERT_EQ(r2.kidnaps, 1u);
  EXPECT_EQ(r2.recovered, 1u);
  EXPECT_NEAR(r2.recover_median_s, 1.5, 1e-9);

  ASSERT_EQ(s.kidnaps.size(), 1u);
  EXPECT_EQ(s.kidnaps[0].robot, 2);
  EXPECT_NEAR(s.kidnaps[0].t_s, 5.0, 1e-9);
  EXPECT_NEAR(s.kidnaps[0].jump_m, std::hypot(4.0, 2.0), 1e-9);
  ASSERT_TRUE(s.kidnaps[0].recover_s);
  EXPECT_NEAR(*s.kidnaps[0].recover_s, 1.5, 1e-9);
  EXPECT_TRUE(s.kidnaps[0].mirrored);  // (2, 1, 0) -> (-2, -1, 180): onto the mirrored pose
  EXPECT_TRUE(s.flips.empty());

  const RobotScores& r3 = s.robots[1];
  EXPECT_EQ(r3.robot, 3);
  EXPECT_EQ(r3.scored, 0u);
  EXPECT_EQ(r3.missing, 5u);
  EXPECT_TRUE(std::isnan(r3.position_median_m));

  const RobotScores& r4 = s.robots[2];
  EXPECT_EQ(r4.kidnaps, 0u);  // odometry explains the 0.6 m steps
  EXPECT_DOUBLE_EQ(r4.correct_half_pct, 100.0);

  EXPECT_EQ(s.overall.robot, 0);
  EXPECT_EQ(s.overall.scored, 105u);
  EXPECT_EQ(s.overall.missing, 5u);
  EXPECT_EQ(s.overall.kidnaps, 1u);
  EXPECT_EQ(s.poses_unmatched, 1u);

  std::ostringstream out;
  printSequenceTable(out, s);
  EXPECT_NE(out.str().find("1/1"), std::string::npos) << out.str();
  std::ostringstream js;
  writeSequenceJson(js, s, "tiny");
  EXPECT_NE(js.str().find("\"recover_s\": 1.5"), std::string::npos) << js.str();
}

TEST(SequenceScoring, AFlipWithoutAKidnapIsReportedWithItsRecovery) {
  // Robot 2's estimate jumps onto the mirror at 3.2 s (no kidnap behind it) and is right again from
  // 3.6 s: one flip, 0.3 s on the wrong half, recovered 0.4 s after it began.
  Fixture f;
  for (auto& p : f.poses)
    if (p.robot == 2 && p.t_s >= 3.15 && p.t_s < 3.55) p.x_m = -2.0, p.y_m = -1.0, p.heading_deg = 180.0;
  const SequenceScores s = scoreSequence(f.ds, f.poses);
  ASSERT_EQ(s.flips.size(), 1u);
  EXPECT_EQ(s.flips[0].robot, 2);
  EXPECT_NEAR(s.flips[0].t_s, 3.2, 1e-9);
  EXPECT_NEAR(s.flips[0].wrong_s, 0.3, 1e-9);
  ASSERT_TRUE(s.flips[0].recover_s);
  EXPECT_NEAR(*s.flips[0].recover_s, 0.4, 1e-9);
  EXPECT_EQ(s.robots[0].flips, 1u);
  EXPECT_EQ(s.overall.flips, 1u);
  std::ostringstream out;
  printSequenceTable(out, s);
  EXPECT_NE(out.str().find("flips"), std::string::npos) << out.str();
}

TEST(SequenceScoring, AFlipAcrossTheCentreLineWithinHalfAMetreEnds) {
  // The truth stands at x = 0.35 m; from 4.0 to 4.5 s the estimate is at x = -0.1 m: within 0.5 m
  // (a "good" row) yet across the line (wrong half). The flip must end where rows are good and on
  // the right half again (4.6 s), and the scoring must finish.
  test::TempDir dir;
  std::string csv =
      "t_s,robot,image,u0,v0,u1,v1,odom_dx_m,odom_dy_m,odom_dtheta_deg,x,y,heading_deg,centre_heading_deg\n";
  std::vector<PoseRecord> poses;
  for (int i = 0; i < 80; ++i) {
    const double t = 0.1 * i;
    csv += seqRow(t, 5, 0.0, 0.35, 0.0, 0.0);
    poses.push_back(pose(t, 5, i >= 40 && i <= 45 ? -0.1 : 0.35, 0.0, 0.0));
  }
  dir.write("dataset.yml", test::datasetYml(false, true));
  dir.write("sequence.csv", csv);
  const dataset::Dataset ds = dataset::loadDataset(dir.str());
  const SequenceScores s = scoreSequence(ds, poses);
  ASSERT_EQ(s.flips.size(), 1u);
  EXPECT_NEAR(s.flips[0].t_s, 4.0, 1e-9);
  EXPECT_NEAR(s.flips[0].wrong_s, 0.5, 1e-9);
  ASSERT_TRUE(s.flips[0].recover_s);
  EXPECT_NEAR(*s.flips[0].recover_s, 0.6, 1e-9);
}

TEST(SequenceScoring, NeverRecoveredKidnapExcludesTheRestFromSettled) {
  Fixture f;
  for (auto& p : f.poses)
    if (p.robot == 2 && p.t_s >= 5.0) p.x_m = 2.0, p.y_m = 1.0, p.heading_deg = 0.0;  // never recovers
  const SequenceScores s = scoreSequence(f.ds, f.poses);
  ASSERT_EQ(s.kidnaps.size(), 1u);
  EXPECT_FALSE(s.kidnaps[0].recover_s);
  EXPECT_EQ(s.robots[0].recovered, 0u);
  EXPECT_EQ(s.robots[0].settled, 20u);  // 3.0 .. 4.9 s
  EXPECT_DOUBLE_EQ(s.robots[0].correct_half_pct, 50.0);
}

TEST(SequenceScoring, RecoveryNeedsAFullSecond) {
  Fixture f;
  // Right at 5.5 .. 6.0 s only (a flicker), then wrong again until 7.0 s, right afterwards.
  for (auto& p : f.poses) {
    if (p.robot != 2 || p.t_s < 5.0) continue;
    const bool right = (p.t_s >= 5.45 && p.t_s < 6.05) || p.t_s >= 6.95;
    p.x_m = right ? -2.0 : 2.0;
    p.y_m = right ? -1.0 : 1.0;
    p.heading_deg = right ? 180.0 : 0.0;
  }
  const SequenceScores s = scoreSequence(f.ds, f.poses);
  ASSERT_EQ(s.kidnaps.size(), 1u);
  ASSERT_TRUE(s.kidnaps[0].recover_s);
  EXPECT_NEAR(*s.kidnaps[0].recover_s, 2.0, 1e-9);
}

TEST(SequenceScoring, CorrectHalfDefinition) {
  EXPECT_TRUE(onCorrectHalf(2.0, 10.0, 1.0, 99.0));     // 89 deg off, same side
  EXPECT_FALSE(onCorrectHalf(2.0, 10.0, 1.0, 101.0));   // 91 deg off
  EXPECT_FALSE(onCorrectHalf(2.0, 10.0, -0.1, 10.0));   // wrong side
  EXPECT_TRUE(onCorrectHalf(0.2, 10.0, -1.0, 10.0));    // |x_true| <= 0.3: side not judged
  EXPECT_TRUE(onCorrectHalf(-1.0, 355.0, -1.0, 5.0));   // wraps: 10 deg off
}

TEST(SequenceScoring, DatasetWithoutSequenceThrows) {
  test::TempDir d;
  d.write("dataset.yml", test::datasetYml(false, false));
  const dataset::Dataset ds = dataset::loadDataset(d.str());
  EXPECT_THROW(scoreSequence(ds, {}), InputError);
}

}  // namespace
}  // namespace natlm::eval
