// `natlm evaluate` end to end through its registered handler: exit codes, stdout table, --json
// read back with the module's own parser, --plots files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "fixture.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/core/error.hpp"
#include "natlm/eval/json.hpp"
#include "natlm/ring/ring.hpp"
#include "refusals.hpp"

#include <opencv2/imgcodecs.hpp>

namespace natlm::eval {
namespace {

int runEvaluate(const std::vector<std::string>& args, std::string* out = nullptr) {
  for (const auto& c : cli::commands())
    if (c.name == "evaluate") {
      std::ostringstream captured;
      // std::cout writes into `captured` until the handler returns or throws.
      struct Restore {
        std::streambuf* old;
        ~Restore() { std::cout.rdbuf(old); }
      } restore{std::cout.rdbuf(captured.rdbuf())};
      const int rc = c.handler(args);
      if (out) *out = captured.str();
      return rc;
    }
  ADD_FAILURE() << "evaluate is not registered";
  return -1;
}

std::string lk(int peakBin) {
  std::string s = "[";
  for (int k = 0; k < 360; ++k) s += std::string(k ? "," : "") + (k == peakBin ? "0.641" : "0.001");
  return s + "]";
}

struct CliFixture {
  test::TempDir d;
  CliFixture() {
    d.write("dataset.yml", test::datasetYml(true, false));
    d.write("frames.csv",
            "image,u0,v0,u1,v1,x,y,heading_deg,pitch_deg,roll_deg,centre_heading_deg\n"
            "images/a.png,0,12,31,12,0.5,0,90,0,0,90\n"
            "images/b.png,0,12,31,12,3,0,180,0,0,180\n");
    d.write("r.jsonl", "{\"image\": \"images/a.png\", \"method\": \"m\", \"likelihood\": " + lk(91) +
                           ", \"elapsed_us\": 10}\n"
                           "not json\n"
                           "{\"image\": \"images/b.png\", \"method\": \"m\", \"likelihood\": " +
                           lk(0) + ", \"elapsed_us\": 30}\n");
  }
};

TEST(EvaluateCli, TableJsonAndPlots) {
  CliFixture f;
  std::string out;
  const int rc = runEvaluate({"--dataset", f.d.str(), "--results", f.d.file("r.jsonl"), "--json",
                              f.d.file("s.json"), "--plots", f.d.file("plots"), "--plot-frames", "1"},
                             &out);
  EXPECT_EQ(rc, 0);
  EXPECT_NE(out.find("2 lines used, 1 skipped"), std::string::npos) << out;
  std::ifstream in(f.d.file("s.json"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const JsonValue j = parseJson(text);
  const JsonValue& m = j.find("methods")->array().at(0);
  EXPECT_EQ(m.find("method")->string(), "m");
  EXPECT_EQ(m.find("frames_scored")->number(), 2.0);
  const JsonValue& all = *m.find("all");
  EXPECT_DOUBLE_EQ(all.find("global_max_pct")->number(), 50.0);  // a: 1 deg off; b: 180 deg off
  EXPECT_DOUBLE_EQ(all.find("local_max_pct")->number(), 50.0);
  EXPECT_DOUBLE_EQ(all.find("ratio_pct")->number(), 100.0);
  EXPECT_DOUBLE_EQ(all.find("mean_elapsed_us")->number(), 20.0);
  EXPECT_DOUBLE_EQ(all.find("bias_deg")->number(),
                   1.0);  // a's peak 1 deg counter-clockwise; b too far to count
  EXPECT_EQ(all.find("bias_frames")->number(), 1.0);
  EXPECT_NE(out.find("orientation (median signed error"), std::string::npos) << out;
  EXPECT_EQ(m.find("near")->find("frames")->number(), 1.0);
  EXPECT_TRUE(std::filesystem::exists(f.d.file("plots/000_a.png")));
  EXPECT_FALSE(std::filesystem::exists(f.d.file("plots/001_b.png")));  // --plot-frames 1
  EXPECT_TRUE(std::filesystem::exists(f.d.file("plots/summary.png")));
}

TEST(EvaluateCli, MinDistanceScoresOnlyFarFrames) {
  // a is 0.5 m from the centre (hit), b 3 m (missed): beyond 2 m only b counts.
  CliFixture f;
  const int rc = runEvaluate({"--dataset", f.d.str(), "--results", f.d.file("r.jsonl"), "--min-distance", "2",
                              "--json", f.d.file("far.json")});
  EXPECT_EQ(rc, 0);
  std::ifstream in(f.d.file("far.json"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const JsonValue j = parseJson(text);
  const JsonValue& m = j.find("methods")->array().at(0);
  EXPECT_EQ(m.find("frames_scored")->number(), 1.0);
  EXPECT_DOUBLE_EQ(m.find("all")->find("global_max_pct")->number(), 0.0);
  EXPECT_EQ(runEvaluate({"--dataset", f.d.str(), "--results", f.d.file("r.jsonl"), "--min-distance", "-1"}),
            2);
}

TEST(EvaluateCli, FramesWithoutGroundTruthAreDescribed) {
  // Frames recorded at a venue (no centre_heading_deg): nothing to score, but the table says what the
  // method found, and the run succeeds; results that match no frame at all still fail.
  CliFixture f;
  f.d.write("frames.csv",
            "image,u0,v0,u1,v1\n"
            "images/a.png,0,12,31,12\n"
            "images/b.png,0,12,31,12\n");
  std::string out;
  EXPECT_EQ(runEvaluate({"--dataset", f.d.str(), "--results", f.d.file("r.jsonl")}, &out), 0);
  EXPECT_NE(out.find("frames without ground truth"), std::string::npos) << out;
  EXPECT_NE(out.find("100.0"), std::string::npos) << out;  // both have a clear peak
  f.d.write("frames.csv", "image,u0,v0,u1,v1\nimages/other.png,0,12,31,12\n");
  EXPECT_EQ(runEvaluate({"--dataset", f.d.str(), "--results", f.d.file("r.jsonl")}, &out), 1);
}

TEST(EvaluateCli, UsageErrorsAndUnknownMethod) {
  CliFixture f;
  EXPECT_EQ(runEvaluate({"--dataset", f.d.str()}), 2);            // neither --results nor --poses
  EXPECT_EQ(runEvaluate({"--results", f.d.file("r.jsonl")}), 2);  // no --dataset
  EXPECT_EQ(runEvaluate({"--dataset", f.d.str(), "--results", f.d.file("r.jsonl"), "--method", "nope"}), 1);
  EXPECT_EQ(runEvaluate({"--dataset", f.d.str(), "--results", f.d.file("r.jsonl"), "--bogus"}), 2);
}

TEST(EvaluateCli, PlotMissesWithTheRing) {
  CliFixture f;
  ring::Ring r;
  r.resolution_deg = 1.0;
  r.bins = 360;
  r.row_offset_px = {0.0f};
  r.y.assign(360, 128.0f);
  r.u.assign(360, 128.0f);
  r.v.assign(360, 128.0f);
  r.weight.assign(360, 1.0f);
  ring::saveRing(r, f.d.file("ring.yml"));
  // Only b (truth 180, peak 0) is missed: it alone is plotted, with the two ring strips.
  EXPECT_EQ(runEvaluate({"--dataset", f.d.str(), "--results", f.d.file("r.jsonl"), "--plots", f.d.file("p"),
                         "--plot-misses", "--ring", f.d.file("ring.yml")}),
            0);
  EXPECT_FALSE(std::filesystem::exists(f.d.file("p/000_a.png")));
  ASSERT_TRUE(std::filesystem::exists(f.d.file("p/000_b.png")));
  EXPECT_EQ(runEvaluate({"--dataset", f.d.str(), "--results", f.d.file("r.jsonl"), "--plots", f.d.file("q"),
                         "--plot-misses"}),
            0);
  EXPECT_GT(cv::imread(f.d.file("p/000_b.png")).rows, cv::imread(f.d.file("q/000_b.png")).rows);
  // Plot options without --plots, and a ring file that is not there.
  EXPECT_EQ(runEvaluate({"--dataset", f.d.str(), "--results", f.d.file("r.jsonl"), "--plot-misses"}), 2);
  try {
    runEvaluate({"--dataset", f.d.str(), "--results", f.d.file("r.jsonl"), "--plots", f.d.file("x"), "--ring",
                 f.d.file("none.yml")});
    ADD_FAILURE() << "accepted a missing ring";
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("none.yml"), std::string::npos) << e.what();
  }
}

TEST(EvaluateCli, PosesOfASequence) {
  test::TempDir d;
  d.write("dataset.yml", test::datasetYml(false, true));
  d.write(
      "sequence.csv",
      "t_s,robot,image,u0,v0,u1,v1,odom_dx_m,odom_dy_m,odom_dtheta_deg,x,y,heading_deg,centre_heading_deg\n"
      "0.0,1,,,,,,0,0,0,2.0,0.0,0.0,\n"
      "0.5,1,,,,,,0,0,0,2.0,0.0,0.0,\n"
      "1.0,1,,,,,,0,0,0,2.0,0.0,0.0,\n");
  d.write("p.jsonl",
          "{\"t_s\": 0.0, \"robot\": 1, \"x\": 2.3, \"y\": 0.4, \"heading_deg\": 10}\n"
          "{\"t_s\": 0.5, \"robot\": 1, \"x\": -2.0, \"y\": 0.0, \"heading_deg\": 180}\n"
          "{\"t_s\": 1.0, \"robot\": 1, \"x\": 2.0, \"y\": 0.0}\n");  // no heading: skipped
  std::string out;
  EXPECT_EQ(
      runEvaluate({"--dataset", d.str(), "--poses", d.file("p.jsonl"), "--json", d.file("s.json")}, &out), 0);
  EXPECT_NE(out.find("2 lines used, 1 skipped"), std::string::npos) << out;
  std::ifstream in(d.file("s.json"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const JsonValue doc = parseJson(text);
  ASSERT_NE(doc.find("overall"), nullptr) << text;
  const JsonValue& all = *doc.find("overall");
  EXPECT_EQ(all.find("scored")->number(), 2.0);
  EXPECT_EQ(all.find("missing")->number(), 1.0);
  EXPECT_DOUBLE_EQ(all.find("correct_half_pct")->number(), 50.0);
  EXPECT_DOUBLE_EQ(all.find("position_median_m")->number(), 0.5 * (0.5 + 4.0));  // errors 0.5 and 4
}

}  // namespace
}  // namespace natlm::eval
