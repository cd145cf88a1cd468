// Results and pose readers: good lines, renormalisation, and bad lines reported and skipped.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

#include "fixture.hpp"
#include "natlm/core/error.hpp"
#include "natlm/eval/results_io.hpp"
#include "refusals.hpp"

namespace natlm::eval {
namespace {

std::string likelihoodJson(int n, double each) {
  std::string s = "[";
  for (int k = 0; k < n; ++k) s += (k ? ", " : "") + std::to_string(each);
  return s + "]";
}

std::string line(const std::string& image, const std::string& method, const std::string& lk,
                 const std::string& extra = "") {
  return "{\"image\": \"" + image + "\", \"method\": \"" + method + "\", \"likelihood\": " + lk +
         ", \"elapsed_us\": 41.5" + extra + "}\n";
}

TEST(ResultsIo, ReadsGoodLinesWithExtraKeys) {
  const std::string text = line("images/a.png", "xcorr", "[0.25, 0.25, 0.5, 0.0]",
                                ", \"confidence\": 0.7, \"modes\": [[90.0, 0.5, 3.0]]") +
                           "\n" + line("images/b.png", "xcorr", "[0.1, 0.2, 0.3, 0.4]");
  const ResultsFile f = parseResults(text, "r.jsonl");
  ASSERT_TRUE(f.errors.empty()) << f.errors.front();
  EXPECT_TRUE(f.warnings.empty());
  ASSERT_EQ(f.records.size(), 2u);
  EXPECT_EQ(f.lines, 2u);  // the blank line is not counted
  EXPECT_EQ(f.records[0].image, "images/a.png");
  EXPECT_EQ(f.records[0].method, "xcorr");
  EXPECT_DOUBLE_EQ(f.records[0].likelihood[2], 0.5);
  EXPECT_DOUBLE_EQ(f.records[0].elapsed_us, 41.5);
  ASSERT_TRUE(f.records[0].confidence);
  EXPECT_DOUBLE_EQ(*f.records[0].confidence, 0.7);
  EXPECT_FALSE(f.records[1].confidence);
  EXPECT_EQ(f.records[1].line, 3);
}

TEST(ResultsIo, RenormalisesWithAWarning) {
  const ResultsFile f = parseResults(line("a", "m", "[1, 1, 1, 1]"), "r.jsonl");
  ASSERT_EQ(f.records.size(), 1u);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].find("r.jsonl:1"), std::string::npos);
  for (double p : f.records[0].likelihood) EXPECT_DOUBLE_EQ(p, 0.25);
  // Within 1e-3 of 1: renormalised silently.
  const ResultsFile g = parseResults(line("a", "m", "[0.25, 0.25, 0.25, 0.2505]"), "r.jsonl");
  EXPECT_TRUE(g.warnings.empty());
  EXPECT_NEAR(g.records[0].likelihood[3], 0.2505 / 1.0005, 1e-15);
}

TEST(ResultsIo, BadLinesAreReportedAndSkipped) {
  std::string text;
  text += line("ok1", "m", "[0.25, 0.25, 0.25, 0.25]");     // 1
  text += "{\"image\": \"x\", \"method\": \"m\"\n";         // 2 truncated
  text += line("neg", "m", "[0.5, 0.5, -0.25, 0.25]");      // 3 negative
  text += line("empty", "m", "[]");                         // 4 empty
  text += line("zero", "m", "[0, 0, 0, 0]");                // 5 sums to 0
  text += line("nbins", "m", "[0.2, 0.2, 0.2, 0.2, 0.2]");  // 6 other N in the same method
  text += line("ok1", "m", "[0.25, 0.25, 0.25, 0.25]");     // 7 duplicate
  text += "{\"method\": \"m\", \"likelihood\": [1,0,0,0], \"elapsed_us\": 1}\n";  // 8 no image
  text += line("str", "m", "[0.25, \"0.25\", 0.25, 0.25]");                       // 9 string in array
  text += line("nan", "m", "[NaN, 0.25, 0.25, 0.25]");                            // 10 NaN literal
  text += "\x01\xff garbage\n";                                                   // 11
  text += line("ok2", "other", "[0.2, 0.2, 0.2, 0.2, 0.2]");  // 12 another method may use another N
  const ResultsFile f = parseResults(text, "r.jsonl");
  ASSERT_EQ(f.records.size(), 2u);
  EXPECT_EQ(f.records[0].image, "ok1");
  EXPECT_EQ(f.records[1].image, "ok2");
  ASSERT_EQ(f.errors.size(), 10u);
  const char* expected[] = {"r.jsonl:2", "r.jsonl:3", "r.jsonl:4", "r.jsonl:5",  "r.jsonl:6",
                            "r.jsonl:7", "r.jsonl:8", "r.jsonl:9", "r.jsonl:10", "r.jsonl:11"};
  for (std::size_t i = 0; i < f.errors.size(); ++i)
    EXPECT_NE(f.errors[i].find(expected[i]), std::string::npos) << f.errors[i];
  EXPECT_NE(f.errors[1].find("likelihood[2]"), std::string::npos) << f.errors[1];
  EXPECT_NE(f.errors[6].find("image"), std::string::npos) << f.errors[6];
}

TEST(ResultsIo, MissingFileThrowsNamingIt) {
  try {
    readResults("/nonexistent/r.jsonl");
    FAIL();
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("/nonexistent/r.jsonl"), std::string::npos);
  }
}

TEST(ResultsIo, ReadsFromDiskWithCrLf) {
  test::TempDir d;
  d.write("r.jsonl", "{\"image\": \"a\", \"method\": \"m\", \"likelihood\": " +
                         likelihoodJson(360, 1.0 / 360) + ", \"elapsed_us\": 3}\r\n");
  const ResultsFile f = readResults(d.file("r.jsonl"));
  ASSERT_EQ(f.records.size(), 1u);
  EXPECT_EQ(f.records[0].likelihood.size(), 360u);
}

TEST(PosesIo, ReadsPosesAndRejectsBadOnes) {
  const std::string text =
      "{\"t_s\": 1.23, \"robot\": 2, \"x\": 0.51, \"y\": -1.2, \"heading_deg\": 87.0, \"hypotheses\": 3, "
      "\"weight\": 0.91}\n"
      "{\"t_s\": 1.5, \"robot\": 2, \"x\": 0.5, \"y\": -1.2, \"heading_deg\": 80}\n"
      "{\"t_s\": 1.6, \"robot\": 2.5, \"x\": 0.5, \"y\": -1.2, \"heading_deg\": 80}\n"
      "{\"t_s\": 1.7, \"robot\": 2, \"y\": -1.2, \"heading_deg\": 80}\n"
      "{\"t_s\": 1.8, \"robot\": 2, \"x\": 0.5, \"y\": -1.2, \"heading_deg\": 80, \"weight\": 2}\n";
  const PosesFile f = parsePoses(text, "p.jsonl");
  ASSERT_EQ(f.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(f.poses[0].t_s, 1.23);
  EXPECT_EQ(f.poses[0].robot, 2);
  EXPECT_DOUBLE_EQ(f.poses[0].y_m, -1.2);
  EXPECT_EQ(f.poses[0].hypotheses, 3);
  EXPECT_DOUBLE_EQ(f.poses[0].weight, 0.91);
  EXPECT_DOUBLE_EQ(f.poses[1].weight, 1.0);
  ASSERT_EQ(f.errors.size(), 3u);
  EXPECT_NE(f.errors[0].find("robot"), std::string::npos);
  EXPECT_NE(f.errors[1].find("p.jsonl:4"), std::string::npos);
  EXPECT_NE(f.errors[1].find("x"), std::string::npos);
  EXPECT_NE(f.errors[2].find("weight"), std::string::npos);
}

TEST(ResultsIo, FuzzEntryPointSurvivesRandomBytesAndMutations) {
  std::mt19937 rng(12345);
  const std::string seed = line("a", "m", "[0.25, 0.25, 0.25, 0.25]", ", \"confidence\": 0.5");
  for (int i = 0; i < 3000; ++i) {
    std::string s = seed;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % (s.size() + 1);
      switch (rng() % 3) {
        case 0:
          s.insert(s.begin() + static_cast<long>(at), static_cast<char>(rng() & 0xFF));
          break;
        case 1:
          if (at < s.size()) s.erase(at, 1);
          break;
        default:
          if (at < s.size()) s[at] = static_cast<char>(rng() & 0xFF);
      }
    }
    EXPECT_EQ(natlmFuzzResultsLine(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()), 0);
  }
  const std::string deep(100000, '[');
  EXPECT_EQ(natlmFuzzResultsLine(reinterpret_cast<const std::uint8_t*>(deep.data()), deep.size()), 0);
}

}  // namespace
}  // namespace natlm::eval
