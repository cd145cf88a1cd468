// config/landmarks.yml: the shipped file loads; a missing or out-of-range key names itself.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "natlm/core/config.hpp"
#include "natlm/landmarks/params.hpp"
#include "refusals.hpp"

namespace natlm::landmarks {
namespace {

std::string shipped() {
  std::ifstream f(std::string(NATLM_SOURCE_DIR) + "/config/landmarks.yml");
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(Params, ShippedConfigLoads) {
  const LandmarksParams p = loadParams(std::string(NATLM_SOURCE_DIR) + "/config/landmarks.yml");
  EXPECT_DOUBLE_EQ(p.bands.edge_threshold, 30.0);  // the report's threshold
  EXPECT_DOUBLE_EQ(p.matching.colour_threshold, 30.0);
  EXPECT_GT(p.triangulation.min_intersection_angle_deg, 0.0);
}

TEST(Params, MissingKeyNamesIt) {
  std::string y = shipped();
  const auto pos = y.find("  min_band_px:");
  ASSERT_NE(pos, std::string::npos);
  y.erase(pos, y.find('\n', pos) - pos + 1);
  try {
    (void)loadParams(Config::fromString(y, "landmarks.yml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("edges.min_band_px"), std::string::npos) << e.what();
  }
}

TEST(Params, OutOfRangeNamesTheKey) {
  std::string y = shipped();
  const auto pos = y.find("cluster_radius_m: 0.3");
  ASSERT_NE(pos, std::string::npos);
  y.replace(pos, 21, "cluster_radius_m: -1.0");
  try {
    (void)loadParams(Config::fromString(y, "landmarks.yml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("relocalisation.cluster_radius_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace natlm::landmarks
