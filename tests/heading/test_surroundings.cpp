// Surroundings distances for a ring (natlm ring build --distances): interpolation, gaps, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "mutate.hpp"
#include "natlm/core/error.hpp"
#include "refusals.hpp"
#include "scratch.hpp"
#include "surroundings.hpp"

namespace {
std::string writeCsv(const std::string& name, const std::string& text) {
  const auto p = natlm::testsupport::testScratch().path() / ("surroundings_" + name + ".csv");
  std::ofstream(p) << text;
  return p.string();
}
}  // namespace

TEST(Surroundings, InterpolatesInBearingAndLeavesWideGapsUnknown) {
  // Known at 0 (4 m), 4 (6 m) and 350 (5 m); 4..350 is wider than the 10-degree limit.
  const auto path = writeCsv("ok", "bearing_deg,distance_m\n0,4\n4,6\n10,\n350,5\n");
  const auto d = natlm::heading::cli::loadSurroundings(path, 360, 1.0);
  ASSERT_EQ(d.size(), 360u);
  EXPECT_FLOAT_EQ(d[0], 4.0f);
  EXPECT_FLOAT_EQ(d[2], 5.0f);    // halfway between 0 and 4 deg
  EXPECT_FLOAT_EQ(d[355], 4.5f);  // across the seam: halfway between 350 and 360
  EXPECT_FLOAT_EQ(d[100], 0.0f);  // 4..350: unknown
  std::filesystem::remove(path);
}

TEST(Surroundings, BadRowsNameFileAndLine) {
  const auto neg = writeCsv("neg", "bearing_deg,distance_m\n0,4\n5,-1\n");
  try {
    natlm::heading::cli::loadSurroundings(neg, 360, 1.0);
    FAIL() << "a negative distance was accepted";
  } catch (const natlm::InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find(":3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("distance_m"), std::string::npos) << e.what();
  }
  const auto nan = writeCsv("nan", "bearing_deg,distance_m\nnan,4\n");
  EXPECT_THROW(natlm::heading::cli::loadSurroundings(nan, 360, 1.0), natlm::InputError);
  const auto range = writeCsv("range", "bearing_deg,distance_m\n360,4\n");
  EXPECT_THROW(natlm::heading::cli::loadSurroundings(range, 360, 1.0), natlm::InputError);
  const auto none = writeCsv("none", "bearing_deg,distance_m\n0,\n");
  EXPECT_THROW(natlm::heading::cli::loadSurroundings(none, 360, 1.0), natlm::InputError);
  const auto cols = writeCsv("cols", "bearing,distance\n0,4\n");
  EXPECT_THROW(natlm::heading::cli::loadSurroundings(cols, 360, 1.0), natlm::InputError);
  EXPECT_THROW(natlm::heading::cli::loadSurroundings("/nonexistent/s.csv", 360, 1.0), natlm::InputError);
  for (const auto& p : {neg, nan, range, none, cols}) std::filesystem::remove(p);
}

TEST(Surroundings, MutatedFilesLoadOrNameTheFile) {
  const std::string good = "bearing_deg,distance_m\n0,4.5\n0.25,4.5\n90,\n180,7.25\n359.75,4.5\n";
  static const std::string alphabet = ",\n-.e0123456789naif ";
  std::mt19937 rng(99);
  const auto path = writeCsv("fuzz", good);
  for (int i = 0; i < 500; ++i) {
    const std::string s = natlm::testsupport::mutate(good, rng, alphabet);
    std::ofstream(path) << s;
    try {
      const auto d = natlm::heading::cli::loadSurroundings(path, 1440, 0.25);
      ASSERT_EQ(d.size(), 1440u);
      for (float x : d) ASSERT_TRUE(std::isfinite(x) && x >= 0.0f) << s;
    } catch (const natlm::InputError& e) {
      natlm::testsupport::noteRefusal(e.what());
      ASSERT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(path);
}
