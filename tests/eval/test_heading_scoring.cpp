// Heading scoring on hand-made distributions with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "fixture.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/eval/heading_scoring.hpp"
#include "natlm/eval/json.hpp"

namespace natlm::eval {
namespace {

std::vector<double> uniform(std::size_t n) { return std::vector<double>(n, 1.0 / static_cast<double>(n)); }

// 360 bins, background b, bumps at the given bins with the given heights, normalised.
std::vector<double> peaks(std::vector<std::pair<int, double>> bumps, double b = 1.0) {
  std::vector<double> p(360, b);
  for (auto [k, h] : bumps) p[static_cast<std::size_t>(k)] = h;
  double s = 0.0;
  for (double x : p) s += x;
  for (double& x : p) x /= s;
  return p;
}

TEST(HeadingPrimitives, ArgmaxAtTruthIsAGlobalHit) {
  const FrameScore f = scoreFrame(peaks({{90, 10.0}}), 92.0, std::nullopt);
  EXPECT_DOUBLE_EQ(f.argmax_deg, 90.0);
  EXPECT_DOUBLE_EQ(f.error_deg, 2.0);
  EXPECT_TRUE(f.global_hit);
  EXPECT_TRUE(f.local_hit);
  EXPECT_DOUBLE_EQ(f.confidence, 10.0 / 369.0);  // no confidence key: the largest bin
}

TEST(HeadingPrimitives, SecondPeakAtTruthIsLocalNotGlobal) {
  const FrameScore f = scoreFrame(peaks({{90, 10.0}, {270, 5.0}}), 268.0, 0.4);
  EXPECT_DOUBLE_EQ(f.argmax_deg, 90.0);
  EXPECT_DOUBLE_EQ(f.error_deg, 178.0);
  EXPECT_FALSE(f.global_hit);
  EXPECT_TRUE(f.local_hit);
  EXPECT_DOUBLE_EQ(f.confidence, 0.4);
  // Truth 6 deg from both peaks: neither hit.
  const FrameScore g = scoreFrame(peaks({{90, 10.0}, {270, 5.0}}), 276.0, std::nullopt);
  EXPECT_FALSE(g.global_hit);
  EXPECT_FALSE(g.local_hit);
}

TEST(HeadingPrimitives, HitBoundaryIsFiveDegreesInclusive) {
  EXPECT_TRUE(scoreFrame(peaks({{90, 10.0}}), 95.0, std::nullopt).global_hit);
  EXPECT_FALSE(scoreFrame(peaks({{90, 10.0}}), 95.01, std::nullopt).global_hit);
}

TEST(HeadingPrimitives, UniformScoresLn360) {
  for (std::size_t n : {360u, 72u, 1000u}) {
    EXPECT_NEAR(negLogDensityPerDeg(uniform(n), 123.4), std::log(360.0), 1e-12) << n;
    const FrameScore f = scoreFrame(uniform(n), 200.0, std::nullopt);
    EXPECT_NEAR(f.nll, 5.886104031450156, 1e-12);
  }
  // A flat distribution has no local maximum.
  EXPECT_TRUE(localMaximaDeg(uniform(360)).empty());
}

TEST(HeadingPrimitives, NllUsesTheBinContainingTheTruthAndAFloor) {
  // 4 bins of 90 deg: bin 1 covers [45, 135). Density 0.7/90 per degree.
  const std::vector<double> p{0.1, 0.7, 0.2, 0.0};
  EXPECT_NEAR(negLogDensityPerDeg(p, 134.9), -std::log(0.7 / 90.0), 1e-12);
  EXPECT_NEAR(negLogDensityPerDeg(p, 135.0), -std::log(0.2 / 90.0), 1e-12);
  EXPECT_NEAR(negLogDensityPerDeg(p, 359.0), -std::log(0.1 / 90.0), 1e-12);   // wraps into bin 0
  EXPECT_NEAR(negLogDensityPerDeg(p, 300.0), -std::log(1e-12 / 90.0), 1e-9);  // zero bin: floored
}

TEST(HeadingPrimitives, WrapAroundAt359And0) {
  const FrameScore a = scoreFrame(peaks({{359, 10.0}}), 1.0, std::nullopt);
  EXPECT_DOUBLE_EQ(a.error_deg, 2.0);
  EXPECT_TRUE(a.global_hit);
  const FrameScore b = scoreFrame(peaks({{0, 10.0}}), 357.0, std::nullopt);
  EXPECT_DOUBLE_EQ(b.error_deg, 3.0);
  EXPECT_TRUE(b.global_hit);
  // Mass within 5 deg of 358 deg: bins 353..359 and 0..3 (11 bins) hold the peak at 0.
  const auto p = peaks({{0, 10.0}});
  EXPECT_NEAR(massWithinDeg(p, 358.0, 5.0), 20.0 / 369.0, 1e-12);
  // A local maximum whose plateau spans the wrap: bins 358, 359, 0, 1, 2 -> centre 0 deg.
  const auto q = peaks({{358, 3.0}, {359, 3.0}, {0, 3.0}, {1, 3.0}, {2, 3.0}, {180, 9.0}});
  const auto m = localMaximaDeg(q);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_TRUE((m[0] == 0.0 && m[1] == 180.0) || (m[0] == 180.0 && m[1] == 0.0));
}

TEST(HeadingPrimitives, PlateauCountsOnceAtItsCentre) {
  auto p = peaks({{100, 4.0}, {101, 4.0}, {102, 4.0}, {103, 4.0}, {104, 4.0}});
  auto m = localMaximaDeg(p);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(m[0], 102.0);
  // Even-length plateau: the centre lies between two bin centres.
  p = peaks({{100, 4.0}, {101, 4.0}, {102, 4.0}, {103, 4.0}});
  m = localMaximaDeg(p);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(m[0], 101.5);
  // A shoulder (a flat run with a higher bin beside it) is not a maximum.
  p = peaks({{100, 4.0}, {101, 4.0}, {102, 6.0}});
  m = localMaximaDeg(p);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(m[0], 102.0);
  // A wide secondary plateau: its centre, not its edge, must be within 5 deg for a local hit.
  p = peaks({{10, 9.0},
             {200, 4.0},
             {201, 4.0},
             {202, 4.0},
             {203, 4.0},
             {204, 4.0},
             {205, 4.0},
             {206, 4.0},
             {207, 4.0},
             {208, 4.0},
             {209, 4.0},
             {210, 4.0},
             {211, 4.0},
             {212, 4.0},
             {213, 4.0},
             {214, 4.0},
             {215, 4.0},
             {216, 4.0}});
  EXPECT_TRUE(scoreFrame(p, 212.0, std::nullopt).local_hit);   // centre 208
  EXPECT_FALSE(scoreFrame(p, 201.0, std::nullopt).local_hit);  // on the plateau, 7 deg from its centre
}

TEST(HeadingPrimitives, MassWithinFiveDegrees) {
  const auto p = uniform(360);
  EXPECT_NEAR(massWithinDeg(p, 10.0, 5.0), 11.0 / 360.0, 1e-12);  // bins 5..15
  EXPECT_NEAR(massWithinDeg(p, 10.5, 5.0), 10.0 / 360.0, 1e-12);  // bins 6..15
}

// The report's section 4.3 figures: 141 local and 44 global hits of 200 -> 70.50, 22.00, 31.21.
TEST(HeadingFigures, RatioAsTheReportPrintsIt) {
  std::vector<FrameScore> frames(200);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i].local_hit = i < 141;
    frames[i].global_hit = i < 44;
    frames[i].error_deg = static_cast<double>(i);
    frames[i].elapsed_us = static_cast<double>(i + 1);
  }
  const HeadingFigures g = summariseFrames(frames);
  EXPECT_DOUBLE_EQ(g.local_pct, 70.5);
  EXPECT_DOUBLE_EQ(g.global_pct, 22.0);
  EXPECT_NEAR(g.ratio_pct, 31.2056737588652, 1e-9);
  EXPECT_DOUBLE_EQ(g.median_error_deg, 99.5);
  EXPECT_DOUBLE_EQ(g.within10_pct, 5.5);  // errors 0..10
  EXPECT_DOUBLE_EQ(g.mean_elapsed_us, 100.5);
  EXPECT_DOUBLE_EQ(g.p95_elapsed_us, 190.0);                            // nearest rank: the 190th of 200
  EXPECT_NEAR(g.sd_elapsed_us, std::sqrt(200.0 * 201.0 / 12.0), 1e-9);  // 1..200: n(n+1)/12
  EXPECT_TRUE(std::isnan(summariseFrames({}).ratio_pct));
}

TEST(HeadingPrimitives, SignedErrorIsCounterClockwisePositiveAndWraps) {
  EXPECT_DOUBLE_EQ(scoreFrame(peaks({{90, 10.0}}), 92.0, std::nullopt).signed_error_deg, -2.0);
  EXPECT_DOUBLE_EQ(scoreFrame(peaks({{1, 10.0}}), 358.0, std::nullopt).signed_error_deg, 3.0);
  EXPECT_DOUBLE_EQ(scoreFrame(peaks({{359, 10.0}}), 2.0, std::nullopt).signed_error_deg, -3.0);
}

// A ring turned by b moves every peak by b: the bias is the median signed error of the frames within
// 10 degrees, so a few far misses do not drag it.
TEST(HeadingFigures, BiasIsTheMedianSignedErrorOfTheNearFrames) {
  std::vector<FrameScore> frames(6);
  const double e[] = {1.0, 2.5, 3.0, -170.0, 9.0, 60.0};
  for (std::size_t i = 0; i < 6; ++i) {
    frames[i].signed_error_deg = e[i];
    frames[i].error_deg = std::fabs(e[i]);
  }
  const HeadingFigures g = summariseFrames(frames);
  EXPECT_EQ(g.bias_frames, 4u);  // 1, 2.5, 3, 9
  EXPECT_DOUBLE_EQ(g.bias_deg, 2.75);
  frames.resize(4);
  frames[0].signed_error_deg = frames[1].signed_error_deg = frames[2].signed_error_deg = 45.0;
  frames[0].error_deg = frames[1].error_deg = frames[2].error_deg = 45.0;
  const HeadingFigures none = summariseFrames(frames);
  EXPECT_EQ(none.bias_frames, 0u);
  EXPECT_TRUE(std::isnan(none.bias_deg));
}

TEST(HeadingFigures, MostConfidentHalf) {
  std::vector<FrameScore> frames(5);
  const double conf[] = {0.9, 0.1, 0.8, 0.7, 0.2};
  const bool hit[] = {true, true, false, true, true};
  for (std::size_t i = 0; i < 5; ++i) {
    frames[i].confidence = conf[i];
    frames[i].global_hit = hit[i];
  }
  // ceil(5/2) = 3 most confident: 0.9 (hit), 0.8 (miss), 0.7 (hit) -> 2/3.
  EXPECT_NEAR(summariseFrames(frames).confident_half_pct, 200.0 / 3.0, 1e-12);
}

// The symmetry breaker's figures: argmax on the correct half, mass there, confident wrong halves.
TEST(HeadingPrimitives, MassOnTheCorrectHalf) {
  EXPECT_NEAR(massOnHalf(uniform(360), 37.0), 0.5, 1e-12);  // 179 whole bins, two half bins
  EXPECT_NEAR(massOnHalf(uniform(360), 37.5), 0.5, 1e-12);  // 180 whole bins
  auto p = peaks({{100, 1.0}, {280, 3.0}}, 0.0);
  EXPECT_NEAR(massOnHalf(p, 110.0), 0.25, 1e-12);
  EXPECT_NEAR(massOnHalf(p, 290.0), 0.75, 1e-12);
  EXPECT_NEAR(massOnHalf(p, 190.0), 0.5, 1e-12);  // both peaks exactly 90 deg away: half each
  const FrameScore wrong = scoreFrame(p, 110.0, std::nullopt), right = scoreFrame(p, 200.0, std::nullopt);
  EXPECT_FALSE(wrong.correct_half);                               // argmax 280, 170 deg off
  EXPECT_TRUE(right.correct_half);                                // 80 deg off
  EXPECT_FALSE(scoreFrame(p, 190.0, std::nullopt).correct_half);  // exactly 90 deg: not correct
}

TEST(HeadingFigures, WrongHalfPeaksAmongTheMostConfident) {
  std::vector<FrameScore> frames(5);
  const double conf[] = {0.9, 0.1, 0.8, 0.7, 0.2};
  const bool half[] = {true, false, false, true, false};
  for (std::size_t i = 0; i < 5; ++i) {
    frames[i].confidence = conf[i];
    frames[i].correct_half = half[i];
    frames[i].mass_correct_half = half[i] ? 0.9 : 0.3;
  }
  const HeadingFigures g = summariseFrames(frames);
  EXPECT_EQ(g.confident_frames, 3u);      // 0.9, 0.8, 0.7
  EXPECT_EQ(g.confident_wrong_half, 1u);  // 0.8; the wrong halves at 0.1 and 0.2 are not counted
  EXPECT_DOUBLE_EQ(g.correct_half_pct, 40.0);
  EXPECT_NEAR(g.mean_mass_correct_half, (0.9 * 2 + 0.3 * 3) / 5.0, 1e-12);
}

// End to end through a tiny dataset: join on image, missing frames, unmatched results, near/far.
TEST(ScoreHeading, JoinsOnImageAndSplitsNearFar) {
  test::TempDir d;
  d.write("dataset.yml", test::datasetYml(true, false));
  d.write("frames.csv",
          "image,u0,v0,u1,v1,x,y,heading_deg,pitch_deg,roll_deg,centre_heading_deg\n"
          "images/a.png,0,12,31,12,0.5,0.5,90,0,0,90\n"    // near, hit
          "images/b.png,0,12,31,12,3.0,1.0,180,0,0,180\n"  // far, second peak: local only
          "images/c.png,0,12,31,12,-3.0,0,0,0,0,10\n"      // far, miss
          "images/d.png,0,12,31,12,1.0,0,0,0,0,45\n"       // no result: missing
          "images/e.png,0,12,31,12,,,,,,\n");              // no truth
  const dataset::Dataset ds = dataset::loadDataset(d.str());
  ASSERT_EQ(ds.frames.size(), 5u);
  ResultsFile r;
  auto add = [&](const std::string& image, const std::string& method, std::vector<double> p) {
    ResultRecord rec;
    rec.image = image;
    rec.method = method;
    rec.likelihood = std::move(p);
    rec.elapsed_us = 10.0;
    r.records.push_back(rec);
  };
  add("images/a.png", "m", peaks({{90, 10.0}}));
  add("images/b.png", "m", peaks({{0, 10.0}, {180, 5.0}}));
  add("images/c.png", "m", peaks({{100, 10.0}}));
  add("images/e.png", "m", peaks({{100, 10.0}}));
  add("images/zz.png", "m", peaks({{100, 10.0}}));
  add("images/a.png", "other", uniform(360));
  const HeadingScores s = scoreHeading(ds, r, "m");
  EXPECT_EQ(s.bins, 360u);
  EXPECT_EQ(s.frames_with_truth, 4u);
  EXPECT_EQ(s.frames_scored, 3u);
  EXPECT_EQ(s.frames_missing, 1u);
  EXPECT_EQ(s.results_unmatched, 1u);
  EXPECT_EQ(s.results_no_truth, 1u);
  EXPECT_NEAR(s.all.local_pct, 200.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.all.global_pct, 100.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.all.ratio_pct, 50.0);
  EXPECT_DOUBLE_EQ(s.all.median_error_deg, 90.0);  // errors 0, 180, 90
  EXPECT_EQ(s.near.frames, 1u);
  EXPECT_DOUBLE_EQ(s.near.global_pct, 100.0);
  EXPECT_EQ(s.far.frames, 2u);
  EXPECT_DOUBLE_EQ(s.far.local_pct, 50.0);
  EXPECT_DOUBLE_EQ(s.far.global_pct, 0.0);
  EXPECT_EQ(methodsIn(r), (std::vector<std::string>{"m", "other"}));
  // Calibration: every frame lands in one bin; hit rate 1/3 among 3 frames of the same predicted mass
  // would need equal masses, so check only totals and the error bound.
  std::size_t total = 0;
  for (const auto& c : s.calibration) total += c.frames;
  EXPECT_EQ(total, 3u);
  EXPECT_GE(s.calibration_error, 0.0);
  EXPECT_LE(s.calibration_error, 1.0);

  std::ostringstream table;
  printHeadingTable(table, {s});
  EXPECT_NE(table.str().find("66.67"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("50.00"), std::string::npos) << table.str();
}

TEST(ScoreHeading, FramesWithoutTruthAreDescribedNotScored) {
  // Frames recorded at a venue have no ground truth: what the method says of them is summarised
  // (peak, mass near it, flat or not) and they take no part in the scored figures.
  test::TempDir d;
  d.write("dataset.yml", test::datasetYml(true, false));
  d.write("frames.csv",
          "image,u0,v0,u1,v1,x,y,heading_deg,pitch_deg,roll_deg,centre_heading_deg\n"
          "images/a.png,0,12,31,12,0.5,0.5,90,0,0,90\n"  // truth: scored
          "images/b.png,0,12,31,12,,,,,,\n"              // no truth, a clear peak
          "images/c.png,0,12,31,12,,,,,,\n"              // no truth, flat
          "images/d.png,0,12,31,12,,,,,,\n");            // no truth, no result
  const dataset::Dataset ds = dataset::loadDataset(d.str());
  ResultsFile r;
  auto add = [&](const std::string& image, std::vector<double> p, double us) {
    ResultRecord rec;
    rec.image = image;
    rec.method = "m";
    rec.likelihood = std::move(p);
    rec.elapsed_us = us;
    r.records.push_back(rec);
  };
  add("images/a.png", peaks({{90, 10.0}}), 10.0);
  add("images/b.png", peaks({{200, 400.0}}), 20.0);
  add("images/c.png", uniform(360), 30.0);
  const HeadingScores s = scoreHeading(ds, r, "m");
  EXPECT_EQ(s.frames_scored, 1u);
  EXPECT_DOUBLE_EQ(s.all.global_pct, 100.0);
  ASSERT_EQ(s.unscored.size(), 2u);
  EXPECT_EQ(s.unscored[0].image, "images/b.png");
  EXPECT_DOUBLE_EQ(s.unscored[0].argmax_deg, 200.0);
  EXPECT_NEAR(s.unscored[0].mass_near_peak, (400.0 + 10.0) / 759.0, 1e-12);  // the peak and 10 bins of 1
  EXPECT_TRUE(std::isnan(s.unscored[0].truth_deg));
  EXPECT_TRUE(std::isnan(s.unscored[0].nll));
  EXPECT_FALSE(s.unscored[0].global_hit);
  const UnscoredFigures& u = s.without_truth;
  EXPECT_EQ(u.frames, 2u);
  EXPECT_DOUBLE_EQ(u.clear_peak_pct, 50.0);  // b has more than half its mass at the peak
  EXPECT_DOUBLE_EQ(u.flat_pct, 50.0);        // c is uniform
  EXPECT_DOUBLE_EQ(u.mean_elapsed_us, 25.0);
  std::ostringstream table, json;
  printHeadingTable(table, {s});
  EXPECT_NE(table.str().find("frames without ground truth"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("50.0"), std::string::npos) << table.str();
  writeHeadingJson(json, {s}, "x");
  const JsonValue doc = parseJson(json.str());  // (the writer's output is JSON natlm's reader takes)
  const JsonValue* wt = doc.find("methods")->array().at(0).find("without_truth");
  ASSERT_NE(wt, nullptr) << json.str();
  EXPECT_EQ(wt->find("frames")->number(), 2.0) << json.str();
  // A dataset with ground truth everywhere prints no such section.
  std::ostringstream scoredOnly;
  HeadingScores t = s;
  t.unscored.clear();
  t.without_truth = summariseUnscored({}, 360);
  printHeadingTable(scoredOnly, {t});
  EXPECT_EQ(scoredOnly.str().find("frames without ground truth"), std::string::npos);
}

TEST(ScoreHeading, CalibrationOfAPerfectlyCalibratedMethod) {
  // Two frames with all mass within 5 deg of the peak, both hits: predicted 1.0, observed 1.0.
  test::TempDir d;
  d.write("dataset.yml", test::datasetYml(true, false));
  d.write("frames.csv", "image,u0,v0,u1,v1,centre_heading_deg\na,0,1,2,3,10\nb,0,1,2,3,20\n");
  const dataset::Dataset ds = dataset::loadDataset(d.str());
  ResultsFile r;
  for (auto [img, k] : {std::pair<const char*, int>{"a", 10}, {"b", 20}}) {
    ResultRecord rec;
    rec.image = img;
    rec.method = "m";
    rec.likelihood = std::vector<double>(360, 0.0);
    rec.likelihood[static_cast<std::size_t>(k)] = 1.0;
    r.records.push_back(rec);
  }
  const HeadingScores s = scoreHeading(ds, r, "m");
  ASSERT_EQ(s.frames_scored, 2u);
  EXPECT_EQ(s.calibration.back().frames, 2u);
  EXPECT_DOUBLE_EQ(s.calibration.back().mean_predicted, 1.0);
  EXPECT_DOUBLE_EQ(s.calibration.back().hit_rate, 1.0);
  EXPECT_DOUBLE_EQ(s.calibration_error, 0.0);
  EXPECT_DOUBLE_EQ(s.all.mean_mass_near_truth, 1.0);
  EXPECT_NEAR(s.all.mean_nll, -std::log(1.0), 1e-12);
}

}  // namespace
}  // namespace natlm::eval
