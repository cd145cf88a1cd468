// Same seed, same bytes; world files round-trip; the random numbers are the standard's.
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "natlm/core/error.hpp"
#include "natlm/sim/dataset_writer.hpp"
#include "natlm/sim/renderer.hpp"
#include "natlm/sim/scene.hpp"
#include "refusals.hpp"
#include "sim_fixtures.hpp"

namespace natlm::sim {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SimDeterminism, RngFollowsTheStandardEngine) {
  // mt19937_64 with seed 5489: first output 14514284786278117030 (fixed by the C++ standard).
  Rng rng(5489);
  EXPECT_DOUBLE_EQ(rng.uniform(), static_cast<double>(14514284786278117030ULL >> 11) * 0x1.0p-53);
}

TEST(SimDeterminism, NormalHasUnitVariance) {
  Rng rng(42);
  double s = 0, s2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    s += x, s2 += x * x;
  }
  // Standard errors: mean 1/sqrt(n) = 0.007, variance sqrt(2/n) = 0.01; 5 sigma bounds.
  EXPECT_NEAR(s / n, 0.0, 0.035);
  EXPECT_NEAR(s2 / n, 1.0, 0.05);
}

TEST(SimDeterminism, SameSeedSameImageBytes) {
  const World w = randomWorld(21);
  const SimParams p = test::smallParams();
  auto frame = [&](std::uint64_t seed) {
    Renderer r(w, p.camera);
    Rng rng(seed);
    const RobotPose pose = drawPose(p, w.field, rng);
    r.setOccluders(placeOccluders(w, rng, pose.x_m, pose.y_m));
    const Effects fx = drawEffects(p.effects, rng);
    return r.render(pose, fx, rng).clone();
  };
  const cv::Mat a = frame(7), b = frame(7), c = frame(8);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0);
}

TEST(SimDeterminism, RandomWorldIsDeterministicAndRoundTrips) {
  const std::string dir = test::tempDir("world");
  saveWorld(randomWorld(5), dir + "/a.yml");
  saveWorld(randomWorld(5), dir + "/b.yml");
  saveWorld(randomWorld(6), dir + "/c.yml");
  EXPECT_EQ(slurp(dir + "/a.yml"), slurp(dir + "/b.yml"));
  EXPECT_NE(slurp(dir + "/a.yml"), slurp(dir + "/c.yml"));
  // Load and save again: the same text (values are written with 4 decimals).
  const World loaded = loadWorld(dir + "/a.yml");
  saveWorld(loaded, dir + "/d.yml");
  EXPECT_EQ(slurp(dir + "/a.yml"), slurp(dir + "/d.yml"));
  const World orig = randomWorld(5);
  ASSERT_EQ(loaded.segments.size(), orig.segments.size());
  ASSERT_EQ(loaded.objects.size(), orig.objects.size());
  for (std::size_t i = 0; i < orig.objects.size(); ++i) {
    EXPECT_EQ(loaded.objects[i].name, orig.objects[i].name);
    EXPECT_NEAR(loaded.objects[i].x_m, orig.objects[i].x_m, 1e-4);
    EXPECT_NEAR(loaded.objects[i].height_m, orig.objects[i].height_m, 1e-4);
  }
  EXPECT_NEAR(loaded.room.x_max_m, orig.room.x_max_m, 1e-4);
}

TEST(SimDeterminism, WorldFileErrorsNameTheKey) {
  const std::string dir = test::tempDir("world_err");
  saveWorld(test::emptyRoom(), dir + "/ok.yml");
  std::string text = slurp(dir + "/ok.yml");
  const auto pos = text.find("   height_m:");  // the room's
  ASSERT_NE(pos, std::string::npos);
  text.erase(pos, text.find('\n', pos) - pos + 1);
  std::ofstream(dir + "/bad.yml") << text;
  try {
    (void)loadWorld(dir + "/bad.yml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("bad.yml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("room.height_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)presetWorld("no-such-preset", dir), ConfigError);
}

TEST(SimDeterminism, SubSeedsAreDistinct) {
  EXPECT_NE(subSeed(1, 0), subSeed(1, 1));
  EXPECT_NE(subSeed(1, 0), subSeed(2, 0));
  EXPECT_EQ(subSeed(9, 3), subSeed(9, 3));
}

}  // namespace
}  // namespace natlm::sim
