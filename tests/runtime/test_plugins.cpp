// Plugin loading: a real plugin by name, and the three errors a host must report clearly.
#include <gtest/gtest.h>

#include <vector>

#include "natlm/core/config.hpp"
#include "natlm/runtime/plugin_library.hpp"
#include "refusals.hpp"

using namespace natlm;
using namespace natlm::runtime;

namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    natlm::testsupport::noteRefusal(e.what());
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Plugins, EchoLoadsByNameAndDeclaresItsPorts) {
  const auto path = findPlugin("echo", {NATLM_PLUGIN_DIR});
  EXPECT_EQ(path.filename(), "libnatlm_plugin_echo.so");
  auto lib = PluginLibrary::load(path);
  EXPECT_EQ(lib->entry().info->name, "echo");  // the declaration, before any module exists
  EXPECT_EQ(lib->entry().info->config, "runtime/echo.yml");
  EXPECT_EQ(lib->entry().abi_version, kPluginAbiVersion);
  auto m = lib->entry().create(Config::fromString("%YAML:1.0\nmax_age_ms: 0\n"), RobotIdentity{});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->info().name, "echo");
  ASSERT_EQ(m->info().inputs.size(), 1u);
  EXPECT_EQ(m->info().inputs[0].type, "HeadingLikelihood");
  // The module works through a bus: an input sample comes out on the next tick.
  InProcessBus bus;
  m->connect(bus);
  int out = 0;
  float yaw = 0.0f;
  bus.subscribe<HeadingLikelihood>("out", [&](const HeadingLikelihood& h) {
    out += h.player;
    yaw = h.camera_yaw_deg;
  });
  HeadingLikelihood h;
  h.stamp_us = 1;
  h.player = 3;
  h.camera_yaw_deg = 12.5f;
  h.p.assign(360, 1.0f / 360.0f);
  bus.publish("in", h);
  m->tick(bus, 2);
  m->tick(bus, 3);  // nothing new: no second output
  EXPECT_EQ(out, 3);
  EXPECT_EQ(yaw, 12.5f);  // every field of the sample, the camera's yaw too
  m.reset();              // the module goes before its library
}

// What a teammate gets: the heading's modes with the yaw of the camera they belong to.
TEST(Plugins, TeamSummaryCarriesTheCamerasYaw) {
  auto loaded =
      createModule("team_summary", {NATLM_PLUGIN_DIR},
                   Config::load(std::string(NATLM_SOURCE_DIR) + "/config/runtime/team_summary.yml"), {0, 1});
  ASSERT_TRUE(loaded.module);
  std::vector<TeamSummary> got;
  InProcessBus bus;
  loaded.module->connect(bus);
  bus.subscribe<TeamSummary>("natlm/team/summary", [&](const TeamSummary& s) { got.push_back(s); });
  HeadingLikelihood h;
  h.stamp_us = 1'000'000;
  h.player = 1;
  h.confidence = 0.8f;
  h.camera_yaw_deg = -35.0f;
  h.p.assign(360, 0.1f / 359.0f);
  h.p[90] = 0.9f;
  bus.publish("natlm/heading", h);
  loaded.module->tick(bus, 1'000'000);  // the first summary goes out at once
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].camera_yaw_deg, -35.0f);
  ASSERT_GE(got[0].n_modes, 1);
  EXPECT_NEAR(got[0].modes[0].mean_deg, 90.0f, 1.0f);  // the camera's centre-heading
  EXPECT_TRUE((got[0].flags & TeamSummary::kHeadingValid) != 0);
}

TEST(Plugins, MissingConfigKeyFailsNamingIt) {
  auto lib = PluginLibrary::load(findPlugin("echo", {NATLM_PLUGIN_DIR}));
  const std::string e = errorOf([&] {
    (void)lib->entry().create(Config::fromString("%YAML:1.0\nother: 1\n", "echo.yml"), RobotIdentity{});
  });
  EXPECT_NE(e.find("max_age_ms"), std::string::npos) << e;
}

TEST(Plugins, MissingLibraryIsNamed) {
  const std::string e = errorOf([] { (void)findPlugin("no_such_module", {"/nonexistent/dir"}); });
  EXPECT_NE(e.find("libnatlm_plugin_no_such_module.so"), std::string::npos) << e;
  EXPECT_NE(e.find("/nonexistent/dir"), std::string::npos) << e;
  const std::string e2 = errorOf([] { (void)PluginLibrary::load("/nonexistent/libx.so"); });
  EXPECT_NE(e2.find("not found: /nonexistent/libx.so"), std::string::npos) << e2;
}

TEST(Plugins, LibraryWithoutEntryPointIsRefused) {
  const std::string e = errorOf([] { (void)PluginLibrary::load(NATLM_NOT_A_PLUGIN); });
  EXPECT_NE(e.find("no natlm entry point"), std::string::npos) << e;
}

TEST(Plugins, AbiMismatchIsRefusedNamingBothVersions) {
  const std::string e = errorOf([] { (void)PluginLibrary::load(NATLM_WRONG_ABI_PLUGIN); });
  EXPECT_NE(e.find("ABI 999"), std::string::npos) << e;
  EXPECT_NE(e.find("ABI " + std::to_string(kPluginAbiVersion)), std::string::npos) << e;
}
