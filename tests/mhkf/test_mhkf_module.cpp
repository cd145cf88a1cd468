// The mhkf firmware module, loaded as a plugin the way a host loads it, and driven through a bus:
// what it publishes, the order it folds its inputs in, and the inputs it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "natlm/core/config.hpp"
#include "natlm/mhkf/mhkf.hpp"
#include "natlm/runtime/plugin_library.hpp"
#include "refusals.hpp"

namespace natlm {
namespace {

Config moduleConfig(bool pickup_signal, bool use_heading = true) {
  return Config::fromString(std::string("%YAML:1.0\n---\nfilter_config: \"") + NATLM_SOURCE_DIR +
                                "/config/mhkf.yml\"\nring: \"\"\nuse_heading: " + (use_heading ? "1" : "0") +
                                "\npickup_signal: " + (pickup_signal ? "1" : "0") + "\n",
                            "mhkf.yml");
}

/// The module and a bus that records what it publishes on natlm/pose.
struct Rig {
  explicit Rig(bool pickup_signal = true)
      : loaded(runtime::createModule("mhkf", {NATLM_PLUGIN_DIR}, moduleConfig(pickup_signal), {0, 3})) {
    loaded.module->connect(bus);
    bus.subscribe<PoseHypotheses>("natlm/pose", [this](const PoseHypotheses& p) {
      last = p;
      ++published;
    });
  }
  void step(std::int64_t now_us) {
    Odometry o;
    o.stamp_us = now_us;
    bus.publish("natlm/odometry", o);
    loaded.module->tick(bus, now_us);
  }
  ~Rig() { loaded.module.reset(); }  // (before the library, whose code the callbacks point into)

  InProcessBus bus{VerifyContext{0, 0, 0, 0xFEu}};
  runtime::LoadedModule loaded;
  PoseHypotheses last{};
  int published = 0;
};

FieldFeatures centreAhead(std::int64_t stamp_us) {
  FieldFeatures f;
  f.stamp_us = stamp_us;
  f.n = 2;
  f.features[0] = FieldFeature{FieldFeatureKind::kCentreCircle, 2.0, 0.0, 0.05, 1.0};
  f.features[1] = FieldFeature{FieldFeatureKind::kGoalpost, 2.574, 18.1, 0.1, 1.0};
  return f;
}

TEST(MhkfModule, DeclaresItsPortsAndPublishesVerifiedSortedHypotheses) {
  Rig r;
  const ModuleInfo& info = r.loaded.module->info();
  EXPECT_EQ(info.name, "mhkf");
  ASSERT_EQ(info.outputs.size(), 1u);
  EXPECT_EQ(info.outputs[0].topic, "natlm/pose");
  r.step(1'000'000);  // unknown pose: the spread placeholder, published all the same
  ASSERT_EQ(r.published, 1);
  EXPECT_EQ(verify(r.last, VerifyContext{}), nullptr);
  EXPECT_EQ(r.last.player, 3);
  r.bus.publish("natlm/features", centreAhead(1'033'000));
  r.step(1'033'000);
  ASSERT_EQ(r.published, 2);
  EXPECT_EQ(verify(r.last, VerifyContext{}), nullptr);
  EXPECT_NE(r.last.status & mhkf::kReseeded, 0u);  // seeded from the features
  EXPECT_EQ(r.last.stamp_us, 1'033'000);
  for (int i = 1; i < r.last.n; ++i)
    EXPECT_GE(r.last.hypotheses[static_cast<std::size_t>(i - 1)].weight,
              r.last.hypotheses[static_cast<std::size_t>(i)].weight);
  r.step(1'066'000);
  EXPECT_EQ(r.last.status & mhkf::kReseeded, 0u);  // status bits are per cycle
}

TEST(MhkfModule, TakesRelocalisationCandidatesAndRefusesBrokenOnes) {
  Rig r;
  GameEvent up;
  up.stamp_us = 1'000'000;
  r.bus.publish("natlm/game_event", up);
  r.step(1'000'000);
  PoseHypotheses c;
  c.stamp_us = 1'033'000;
  c.player = 3;
  c.n = 1;
  c.hypotheses[0] = {1.0f, -1.0f, 2.0f, 45.0f, {0.04f, 0.0f, 0.0f, 0.09f, 0.0f, 16.0f}};
  r.bus.publish("natlm/pose_candidates", c);
  r.step(1'033'000);
  EXPECT_NE(r.last.status & mhkf::kReseeded, 0u);
  ASSERT_GE(r.last.n, 1);
  EXPECT_NEAR(r.last.hypotheses[0].x_m, -1.0f, 1e-5f);
  EXPECT_NEAR(r.last.hypotheses[0].y_m, 2.0f, 1e-5f);
  EXPECT_NEAR(r.last.hypotheses[0].theta_deg, 45.0f, 1e-4f);
  EXPECT_NEAR(r.last.hypotheses[0].cov[0], 0.09f, 1e-6f);  // the larger of the two position sigmas
  EXPECT_NEAR(r.last.hypotheses[0].cov[5], 16.0f, 1e-3f);
  // Weights that do not sum to one fail verify(): the bus drops the sample, the filter never sees it.
  c.hypotheses[0].weight = 0.5f;
  c.hypotheses[0].x_m = 3.0f;
  r.bus.publish("natlm/pose_candidates", c);
  r.step(1'066'000);
  EXPECT_EQ(r.bus.stats("natlm/pose_candidates").dropped_invalid, 1u);
  EXPECT_NEAR(r.last.hypotheses[0].x_m, -1.0f, 0.05f);
}

TEST(MhkfModule, APickUpReseedsOnlyWithThePickupSignal) {
  for (const bool signal : {true, false}) {
    Rig r(signal);
    r.bus.publish("natlm/features", centreAhead(1'000'000));
    r.step(1'000'000);
    for (int k = 1; k <= 10; ++k) r.step(1'000'000 + 33'000 * k);
    GameEvent up;
    up.stamp_us = 1'400'000;
    r.bus.publish("natlm/game_event", up);
    r.step(1'400'000);
    EXPECT_EQ((r.last.status & mhkf::kReseeded) != 0, signal) << "pickup_signal " << signal;
  }
}

TEST(MhkfModule, IgnoresOtherPlayersHeadings) {
  Rig r;
  r.bus.publish("natlm/features", centreAhead(1'000'000));
  r.step(1'000'000);
  const PoseHypotheses before = r.last;
  HeadingLikelihood h;
  h.stamp_us = 1'033'000;
  h.player = 2;  // not this robot (player 3)
  h.p.assign(360, 0.0f);
  h.p[180] = 1.0f;
  h.confidence = 1.0f;
  r.bus.publish("natlm/heading", h);
  r.step(1'033'000);
  EXPECT_NEAR(r.last.hypotheses[0].theta_deg, before.hypotheses[0].theta_deg, 1.0f);
}

TEST(MhkfModule, AMissingConfigKeyIsNamed) {
  try {
    (void)runtime::createModule("mhkf", {NATLM_PLUGIN_DIR},
                                Config::fromString("%YAML:1.0\n---\nring: \"\"\n", "mhkf_bad.yml"), {0, 3});
    FAIL() << "a config without filter_config was accepted";
  } catch (const std::exception& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("filter_config"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace natlm
