// The sim_source firmware module, loaded as a plugin: what a simulated robot publishes per tick,
// the band it renders, and the referee's pick-up with and without the signal.
#include <gtest/gtest.h>

#include <string>

#include "natlm/core/config.hpp"
#include "natlm/runtime/plugin_library.hpp"
#include "natlm/sim/match.hpp"
#include "natlm/sim/sim_config.hpp"
#include "natlm/sim/world.hpp"
#include "refusals.hpp"

namespace natlm {
namespace {

const std::string kConfig = std::string(NATLM_SOURCE_DIR) + "/config";

Config sourceConfig(bool pickup_signal, double seconds) {
  return Config::fromString(
      "%YAML:1.0\n---\nworld: \"" + kConfig + "/sim/worlds/lab.yml\"\nsim_config: \"" + kConfig +
          "/sim/sim.yml\"\nhorizon_config: \"" + kConfig +
          "/horizon.yml\"\nrobots: 3\nseconds: " + std::to_string(seconds) +
          "\nseed: 5\nband_margin_px: 3\ncamera_every_n: 2\noccluders: 1\npickup_signal: " +
          (pickup_signal ? "1" : "0") + "\n",
      kConfig + "/runtime/sim_source.yml");
}

struct Counts {
  int frames = 0, odometry = 0, features = 0, events = 0, lit_outside_band = 0;
};

Counts play(bool pickup_signal, double seconds) {
  auto loaded =
      runtime::createModule("sim_source", {NATLM_PLUGIN_DIR}, sourceConfig(pickup_signal, seconds), {0, 2});
  InProcessBus bus;
  Counts c;
  bus.subscribe<CameraFrame>("natlm/camera", [&](const CameraFrame& f) {
    ++c.frames;
    EXPECT_EQ(f.player, 2);
    // Only the rows around the kinematic horizon are rendered: the first and last rows stay black.
    for (const int row : {0, f.image.height - 1})
      for (int u = 0; u < f.image.width * 3; ++u)
        if (f.image.data[static_cast<std::size_t>(row) * f.image.stride + static_cast<std::size_t>(u)] != 0) {
          ++c.lit_outside_band;
          break;
        }
  });
  bus.subscribe<Odometry>("natlm/odometry", [&](const Odometry& o) {
    ++c.odometry;
    EXPECT_EQ(o.player, 2);
  });
  bus.subscribe<FieldFeatures>("natlm/features", [&](const FieldFeatures&) { ++c.features; });
  bus.subscribe<GameEvent>("natlm/game_event", [&](const GameEvent&) { ++c.events; });
  const auto rows = static_cast<int>(seconds * 30.0 + 0.5);
  for (int k = 0; k < rows + 10; ++k) loaded.module->tick(bus, 1'000'000 + k * 33'333);  // 10 past the end
  loaded.module.reset();
  return c;
}

TEST(SimSource, PublishesEveryRowAndAFramePerNRowsRenderingOnlyTheBand) {
  const Counts c = play(true, 4.0);
  EXPECT_EQ(c.odometry, 120);  // one row per tick, nothing after the match
  EXPECT_EQ(c.features, 120);
  EXPECT_EQ(c.frames, 60);  // camera_every_n: 2
  EXPECT_EQ(c.lit_outside_band, 0);
}

TEST(SimSource, TheRefereesPickUpComesOnlyWithTheSignal) {
  // The same match as the module plays: its kidnaps of robot 2.
  const sim::World world = sim::loadWorld(kConfig + "/sim/worlds/lab.yml");
  const sim::MatchResult m =
      sim::simulateMatch(world, sim::loadSimParams(kConfig + "/sim/sim.yml"), 3, 120.0, 5);
  int kidnaps = 0;
  for (const auto& r : m.rows) kidnaps += r.robot == 2 && r.kidnapped;
  ASSERT_GT(kidnaps, 0) << "seed 5 has no kidnap of robot 2 in 120 s: pick another";
  EXPECT_EQ(play(true, 120.0).events, kidnaps);
  EXPECT_EQ(play(false, 120.0).events, 0);
}

TEST(SimSource, APlayerOutsideTheMatchIsRefused) {
  try {
    (void)runtime::createModule("sim_source", {NATLM_PLUGIN_DIR}, sourceConfig(true, 4.0), {0, 5});
    FAIL() << "player 5 of a 3-robot match was accepted";
  } catch (const std::exception& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("player 5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace natlm
