// The module wrapper, its output representation and its config file.
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/mhkf/mhkf_module.hpp"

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

TEST(Module, TickPublishesSortedVerifiedHypotheses) {
  MhkfParams p;
  MhkfModule m(p, 3);
  const PoseHypotheses& out0 = m.tick();  // unknown pose: the spread placeholder
  EXPECT_TRUE(out0.verify());
  EXPECT_EQ(out0.player, 3);
  EXPECT_GE(out0.count, 1);
  m.onOdometry({0.0, 0.0, 0.0}, 1000);
  const std::array<FieldFeature, 2> seen{FieldFeature{FeatureKind::kCentreCircle, 2.0, 0.0, 0.05, 1.0},
                                         FieldFeature{FeatureKind::kGoalpost, 2.574, 18.1, 0.1, 1.0}};
  m.onFeatures(seen);
  const PoseHypotheses& out = m.tick();
  EXPECT_TRUE(out.verify());
  EXPECT_TRUE(out.status & kReseeded);  // seeded from the features
  for (int i = 1; i < out.count; ++i) EXPECT_GE(out.h[static_cast<std::size_t>(i - 1)].weight, out.h[static_cast<std::size_t>(i)].weight);
  EXPECT_EQ(m.tick().status, 0u);  // status bits are per cycle
}

TEST(Module, VerifyCatchesBrokenMessages) {
  PoseHypotheses ph;
  ph.count = 1;
  ph.h[0] = PoseHypothesis{1.0f, 0.0f, 0.0f, 10.0f, {0.01f, 0.0f, 0.0f, 0.01f, 0.0f, 4.0f}};
  EXPECT_TRUE(ph.verify());
  ph.h[0].theta_deg = 360.0f;
  EXPECT_FALSE(ph.verify());
  ph.h[0].theta_deg = 10.0f;
  ph.h[0].weight = 0.5f;  // does not sum to 1
  EXPECT_FALSE(ph.verify());
  ph.h[0].weight = 1.0f;
  ph.h[0].cov[5] = -1.0f;
  EXPECT_FALSE(ph.verify());
  ph.count = 13;
  EXPECT_FALSE(ph.verify());
}

}  // namespace
}  // namespace natlm::mhkf
