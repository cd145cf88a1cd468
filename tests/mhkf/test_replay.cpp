// A replayed simulated sequence (two robots, 20 s, a kidnap) through runTrack with the simulated
// heading aid: the figures the issue asks for, and a golden output checked in
// (tests/mhkf/data/replay_golden.jsonl; NATLM_UPDATE_GOLDEN=1 rewrites it after a deliberate change).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "natlm/core/angles.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/mhkf/simulated_heading.hpp"
#include "natlm/mhkf/track.hpp"
#include "scratch.hpp"
#include "sim_world.hpp"
#include "track_dataset.hpp"

namespace natlm::mhkf {
namespace {

struct PoseLine {
  double t_s = 0.0;
  int robot = 0;
  double x = 0.0, y = 0.0, heading_deg = 0.0, weight = 0.0;
  int hypotheses = 0;
};

std::vector<PoseLine> parse(const std::string& text) {
  std::vector<PoseLine> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    PoseLine p;
    if (std::sscanf(line.c_str(),
                    "{\"t_s\": %lf, \"robot\": %d, \"x\": %lf, \"y\": %lf, \"heading_deg\": %lf, \"hypotheses\": %d, "
                    "\"weight\": %lf}",
                    &p.t_s, &p.robot, &p.x, &p.y, &p.heading_deg, &p.hypotheses, &p.weight) == 7)
      out.push_back(p);
    else
      ADD_FAILURE() << "malformed pose line: " << line;
  }
  return out;
}

class Replay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new natlm::testsupport::ScratchDir();
    dir_ = new std::string(scratch_->str());
    testing::SimConfig cfg;
    cfg.duration_s = 20.0;
    cfg.kidnap_at_s = 8.0;
    const MhkfParams p;
    seq_ = new testing::SimSequence(testing::simulate(cfg, p.landmarks, p.surround));
    testing::writeDataset(*seq_, *dir_);
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete scratch_;
    delete seq_;
  }
  static std::string run(bool heading, TrackSummary* sum = nullptr) {
    const dataset::Dataset ds = dataset::loadDataset(*dir_);
    EXPECT_TRUE(ds.row_errors.empty());
    MhkfParams p;
    p.use_heading = heading;
    SimulatedHeadingParams shp;
    shp.seed = 3;
    SimulatedHeadingSource src(shp);
    std::ostringstream out;
    const DatasetTrack in = trackInputFrom(ds);
    EXPECT_EQ(in.unknown_feature_kinds, 0u);
    EXPECT_EQ(in.input.rows.size(), ds.sequence.size());
    const TrackSummary s = runTrack(in.input, p, &src, out);
    if (sum) *sum = s;
    return out.str();
  }
  static natlm::testsupport::ScratchDir* scratch_;
  static std::string* dir_;
  static testing::SimSequence* seq_;
};
natlm::testsupport::ScratchDir* Replay::scratch_ = nullptr;
std::string* Replay::dir_ = nullptr;
testing::SimSequence* Replay::seq_ = nullptr;

TEST_F(Replay, ReachesTheIssueFiguresWithHeading) {
  TrackSummary sum;
  const auto poses = parse(run(true, &sum));
  ASSERT_EQ(poses.size(), seq_->rows.size());
  // Correct half after the first 3 s, excluding each kidnap's recovery (<= 3 s, measured below).
  int counted = 0, correct = 0;
  double recovered_at = -1.0;
  std::vector<double> pos_err;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& p = poses[i];
    const auto& t = seq_->rows[i];
    ASSERT_EQ(p.robot, t.robot);
    const double e = std::hypot(p.x - t.x, p.y - t.y);
    const bool ok = e < 0.5 && angularDistance(p.heading_deg, t.th_deg) < 20.0;
    if (t.robot == 2 && t.t_s >= 8.0 && recovered_at < 0.0 && ok) recovered_at = t.t_s;
    const bool in_recovery = t.robot == 2 && t.t_s >= 8.0 && (recovered_at < 0.0 || t.t_s < recovered_at);
    if (t.t_s < 3.0 || in_recovery) continue;
    ++counted;
    pos_err.push_back(e);
    if (onCorrectHalf(p.x, p.y, p.heading_deg, t.x, t.y, t.th_deg)) ++correct;
  }
  ASSERT_GT(recovered_at, 0.0) << "robot 2 never recovered from the kidnap";
  EXPECT_LE(recovered_at - 8.0, 3.0);
  EXPECT_GE(100.0 * correct / counted, 99.0);
  EXPECT_LE(quantile(pos_err, 0.5), 0.15);
  std::printf("replay: recovery %.2f s, correct half %.2f %%, median position error %.3f m, p95 %.3f m\n",
              recovered_at - 8.0, 100.0 * correct / counted, quantile(pos_err, 0.5), quantile(pos_err, 0.95));
}

TEST_F(Replay, WithoutHeadingTheCorrectHalfIsNotGuaranteed) {
  // The symmetric baseline still tracks positions, but after the kidnap it may follow the twin;
  // its correct-half share after recovery time is at most the heading run's.
  TrackSummary with, without;
  run(true, &with);
  run(false, &without);
  EXPECT_LE(without.correct_half, with.correct_half);
  EXPECT_EQ(without.heading_updates, 0u);
}

TEST_F(Replay, MatchesTheGoldenOutput) {
  const std::string text = run(true);
  const std::string golden_path = std::string(NATLM_MHKF_TEST_DATA) + "/replay_golden.jsonl";
  if (const char* u = std::getenv("NATLM_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    std::ofstream(golden_path) << text;
    GTEST_SKIP() << "golden rewritten: " << golden_path;
  }
  std::ifstream g(golden_path);
  ASSERT_TRUE(g) << "missing " << golden_path;
  std::stringstream gs;
  gs << g.rdbuf();
  const auto want = parse(gs.str()), got = parse(text);
  ASSERT_EQ(want.size(), got.size());
  int mismatches = 0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const auto &a = want[i], &b = got[i];
    ASSERT_NEAR(a.t_s, b.t_s, 1e-9);
    ASSERT_EQ(a.robot, b.robot);
    // Tolerances absorb floating-point differences between compilers; a real change moves far more.
    const bool same = std::fabs(a.x - b.x) < 0.02 && std::fabs(a.y - b.y) < 0.02 &&
                      angularDistance(a.heading_deg, b.heading_deg) < 0.5 && std::fabs(a.weight - b.weight) < 0.05;
    if (!same && ++mismatches <= 5)
      ADD_FAILURE() << "row " << i << " t=" << a.t_s << " robot " << a.robot << ": golden (" << a.x << ", " << a.y
                    << ", " << a.heading_deg << ") got (" << b.x << ", " << b.y << ", " << b.heading_deg << ")";
  }
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace natlm::mhkf
