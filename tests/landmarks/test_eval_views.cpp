// `natlm landmarks eval`'s relocalising robot sweeps its head: 1, 3 or 5 frames whose observations
// are turned by the head yaw and pooled (eval_run.cpp). On the module's flat world (fast, no sim),
// more frames must never relocalise worse, and five must do well: a wrong sign or a missing turn
// of the pooled bearings would make the extra frames contradict the first.
#include <gtest/gtest.h>

#include <string>

#include "eval_run.hpp"
#include "eval_scene.hpp"
#include "natlm/landmarks/params.hpp"

namespace natlm::landmarks::eval {
namespace {

SceneStats runFlat(std::uint64_t world_seed, int views) {
  const LandmarksParams params = loadParams(std::string(NATLM_SOURCE_DIR) + "/config/landmarks.yml");
  auto scene = makeFlatScene(world_seed, 3.0);
  EvalOptions opt;
  opt.mapping_pairs = 32;
  opt.trials = 30;
  opt.seed = world_seed;
  opt.views = views;
  opt.no_heading = false;
  return runScene(*scene, params, opt);
}

TEST(EvalViews, MoreFramesRelocaliseAtLeastAsOften) {
  for (std::uint64_t world : {1u, 2u}) {
    const SceneStats one = runFlat(world, 1), three = runFlat(world, 3), five = runFlat(world, 5);
    ASSERT_EQ(one.trials, 30);
    // The map does not depend on the relocalisation frames.
    EXPECT_EQ(one.map_size, five.map_size);
    EXPECT_LE(one.ok, three.ok) << "world " << world;
    EXPECT_LE(three.ok, five.ok) << "world " << world;
    EXPECT_GE(five.ok, 27) << "world " << world << ": five frames relocalise within 0.30 m in 90 % of trials";
  }
}

}  // namespace
}  // namespace natlm::landmarks::eval
