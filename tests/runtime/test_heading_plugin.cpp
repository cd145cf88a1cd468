// The heading plugin end to end: a ring and a camera frame made here, the plugin loaded by name,
// a CameraFrame in, a verified 360-bin HeadingLikelihood out with the frame's stamp and head yaw; a
// frame without the horizon in view (the head looking down) or with an impossible head yaw gives no
// output, and the first says why.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "natlm/core/config.hpp"
#include "natlm/ring/ring.hpp"
#include "natlm/runtime/plugin_library.hpp"
#include "scratch.hpp"
#include "synthetic_ring.hpp"

using namespace natlm;
namespace fs = std::filesystem;

TEST(HeadingPlugin, FrameInVerifiedLikelihoodOut) {
  const natlm::testsupport::ScratchDir scratch;
  const fs::path dir = scratch.path();
  natlm::testsupport::writeSyntheticRing((dir / "ring.yml").string());
  std::ofstream(dir / "heading.yml") << "%YAML:1.0\n---\nmethod: xcorr\nring: ring.yml\n"
                                     << "horizon_config: " << NATLM_SOURCE_DIR << "/config/horizon.yml\n"
                                     << "heading_config: " << NATLM_SOURCE_DIR << "/config/heading.yml\n";
  auto loaded = runtime::createModule("heading", {NATLM_PLUGIN_DIR},
                                      Config::load((dir / "heading.yml").string()), RobotIdentity{0, 2});
  ASSERT_TRUE(loaded.module);
  EXPECT_EQ(loaded.module->info().name, "heading");

  // A BGR frame of vertical stripes, level horizon through the middle.
  constexpr int kW = 320, kH = 240;
  std::vector<std::uint8_t> img(static_cast<std::size_t>(kW * kH * 3));
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u)
      for (int c = 0; c < 3; ++c)
        img[static_cast<std::size_t>((v * kW + u) * 3 + c)] =
            static_cast<std::uint8_t>(128 + 100 * std::sin(u * 0.05 + c));
  CameraFrame f;
  f.stamp_us = 777;
  f.player = 2;
  f.image = ImageView{img.data(), kW, kH, static_cast<std::size_t>(kW * 3), PixelFormat::kBgr8};
  f.horizon = HorizonLine{0.0, 120.0, 319.0, 120.0};
  f.intrinsics = CameraIntrinsics{kW, kH, 300.0, 300.0, 159.5, 119.5, 0.5};
  f.head_yaw_deg = -37.5f;

  InProcessBus bus(VerifyContext{0, 0, 0, 0xFEu});
  loaded.module->connect(bus);
  int got = 0;
  float yaw = 0.0f;
  bus.subscribe<HeadingLikelihood>("natlm/heading", [&](const HeadingLikelihood& h) {
    EXPECT_EQ(h.bins(), 360);
    EXPECT_EQ(h.stamp_us, 777);
    EXPECT_EQ(h.player, 2);
    yaw = h.camera_yaw_deg;
    ++got;
  });
  loaded.module->tick(bus, 1000);  // no frame yet: no output
  EXPECT_EQ(got, 0);
  bus.publish("natlm/camera", f);
  loaded.module->tick(bus, 2000);
  EXPECT_EQ(got, 1);
  EXPECT_EQ(bus.stats("natlm/heading").dropped_invalid, 0u);  // the output passed verify()
  EXPECT_FLOAT_EQ(yaw, -37.5f);  // the likelihood is the camera's: the filter needs the head's yaw
  CameraFrame down = f;
  down.horizon = HorizonLine{0.0, -400.0, 319.0, -400.0};  // far above the image
  testing::internal::CaptureStderr();
  bus.publish("natlm/camera", f);     // a good frame, then before the tick one without a horizon:
  bus.publish("natlm/camera", down);  // the newest frame decides (no likelihood from a scan it overwrote)
  loaded.module->tick(bus, 2500);
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_EQ(got, 1);
  EXPECT_NE(said.find("frame not used: horizon line lies outside the image"), std::string::npos) << said;
  for (const float bad : {std::nanf(""), 181.0f}) {
    f.head_yaw_deg = bad;
    bus.publish("natlm/camera", f);
    loaded.module->tick(bus, 3000);
    EXPECT_EQ(got, 1) << bad;
  }
  // (the bus, declared after the module, goes first: its callbacks point into the plugin)
  fs::remove_all(dir);
}
