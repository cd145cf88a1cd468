// The filter's config file (the module itself: test_mhkf_module.cpp).
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/mhkf/params.hpp"
#include "refusals.hpp"

namespace natlm::mhkf {
namespace {

std::string configText() {
  std::ifstream f(std::string(NATLM_SOURCE_DIR) + "/config/mhkf.yml");
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(Config, TheShippedFileLoadsWithItsValues) {
  const MhkfParams p = loadParams(Config::load(std::string(NATLM_SOURCE_DIR) + "/config/mhkf.yml"));
  EXPECT_EQ(p.max_hypotheses, 12);
  EXPECT_TRUE(p.use_heading);
  EXPECT_DOUBLE_EQ(p.feature_gate_chi2, 13.8);
  EXPECT_EQ(p.landmarks.count(FeatureKind::kGoalpost), 4);
  EXPECT_EQ(p.landmarks.count(FeatureKind::kCorner), 12);
  EXPECT_NEAR(p.landmarks.at(FeatureKind::kPenaltySpot, 1).x_m, -3.2, 1e-12);
  EXPECT_TRUE(p.surround.isConstant());
  EXPECT_DOUBLE_EQ(p.surround.distanceAt(123.0), 8.0);
  EXPECT_TRUE(p.use_ring_distances);
  EXPECT_DOUBLE_EQ(p.twin_llr_nats, 3.0);
  EXPECT_DOUBLE_EQ(p.feature_llr_nats, 6.0);
  EXPECT_DOUBLE_EQ(p.independent_s, 0.3);
}

TEST(Config, AMissingKeyFailsNamingIt) {
  std::string text = configText();
  const auto at = text.find("  gate_chi2:");
  ASSERT_NE(at, std::string::npos);
  text.erase(at, text.find('\n', at) - at + 1);
  try {
    (void)loadParams(Config::fromString(text, "mhkf.yml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("gate_chi2"), std::string::npos) << e.what();
  }
}

TEST(Config, AnUnknownKeyFailsNamingIt) {
  // A retired key (the old heading streak's) or a misspelt one is an error, not ignored.
  std::string text = configText();
  const auto at = text.find("  keep_weight:");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "  max_gap_s: 0.2\n");
  try {
    (void)loadParams(Config::fromString(text, "mhkf.yml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("reseed.max_gap_s"), std::string::npos) << e.what();
  }
}

TEST(Config, AnOutOfRangeValueFails) {
  std::string text = configText();
  const auto at = text.find("max_hypotheses: 12");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 18, "max_hypotheses: 40");
  EXPECT_THROW((void)loadParams(Config::fromString(text, "mhkf.yml")), ConfigError);
}

}  // namespace
}  // namespace natlm::mhkf
