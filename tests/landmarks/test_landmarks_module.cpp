// The landmarks firmware module, loaded as a plugin: colour bands out with the pose they were seen
// from while the filter is sure of it, none while it is not; a landmark map round trip and the
// errors of a bad one.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/landmarks/landmark_map_io.hpp"
#include "natlm/runtime/plugin_library.hpp"
#include "refusals.hpp"
#include "scratch.hpp"

namespace natlm {
namespace {

namespace fs = std::filesystem;
const std::string kConfig = std::string(NATLM_SOURCE_DIR) + "/config";

Config moduleConfig(const std::string& map) {
  return Config::fromString(
      "%YAML:1.0\n---\nlandmarks_config: \"" + kConfig + "/landmarks.yml\"\nhorizon_config: \"" + kConfig +
          "/horizon.yml\"\nmap: \"" + map +
          "\"\nmax_pose_sigma_m: 0.3\nmax_heading_sigma_deg: 10\nrelocalise_every_s: 1\n"
          "candidate_sigma_m: 0.3\ncandidate_sigma_deg: 5\n",
      kConfig + "/runtime/landmarks.yml");
}

/// A 320x240 frame of vertical stripes (bands between strong edges) with a level horizon.
struct StripedFrame {
  static constexpr int kW = 320, kH = 240;
  std::vector<unsigned char> img = std::vector<unsigned char>(static_cast<std::size_t>(kW * kH * 3));
  StripedFrame() {
    for (int v = 0; v < kH; ++v)
      for (int u = 0; u < kW; ++u)
        for (int ch = 0; ch < 3; ++ch)
          img[static_cast<std::size_t>((v * kW + u) * 3 + ch)] =
              static_cast<unsigned char>(((u / 40) % 2) ? 220 : 30);
  }
  CameraFrame frame(std::int64_t stamp_us, float head_yaw_deg) {
    CameraFrame f;
    f.stamp_us = stamp_us;
    f.player = 3;
    f.image = ImageView{img.data(), kW, kH, static_cast<std::size_t>(kW * 3), PixelFormat::kBgr8};
    f.horizon = HorizonLine{0.0, 120.0, 319.0, 120.0};
    f.intrinsics = CameraIntrinsics{kW, kH, 300.0, 300.0, 159.5, 119.5, 0.5};
    f.head_yaw_deg = head_yaw_deg;
    return f;
  }
};

PoseHypotheses poseWithSigma(double sigma_m) {
  PoseHypotheses p;
  p.stamp_us = 1'000'000;
  p.player = 3;
  p.n = 1;
  const auto s2 = static_cast<float>(sigma_m * sigma_m);
  p.hypotheses[0] = {1.0f, 1.0f, -0.5f, 30.0f, {s2, 0.0f, 0.0f, s2, 0.0f, 4.0f}};
  return p;
}

TEST(LandmarksModule, BandsGoOutWithTheOpticalAxisWhileThePoseIsSure) {
  auto loaded = runtime::createModule("landmarks", {NATLM_PLUGIN_DIR}, moduleConfig(""), {0, 3});
  InProcessBus bus;
  loaded.module->connect(bus);
  std::vector<ColourBands> got;
  bus.subscribe<ColourBands>("natlm/bands", [&](const ColourBands& b) { got.push_back(b); });
  StripedFrame s;
  bus.publish("natlm/camera", s.frame(1'000'000, 0.0f));
  loaded.module->tick(bus, 1'000'000);  // no pose yet: nothing
  EXPECT_TRUE(got.empty());
  bus.publish("natlm/pose", poseWithSigma(0.05));
  bus.publish("natlm/camera", s.frame(1'033'000, 15.0f));
  loaded.module->tick(bus, 1'033'000);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(verify(got[0], VerifyContext{}), nullptr);
  EXPECT_GE(got[0].n, 5);  // the stripes: 8 bands, the outer ones open
  EXPECT_FLOAT_EQ(got[0].x_m, 1.0f);
  EXPECT_NEAR(got[0].theta_deg, 45.0f, 1e-4f);  // the body's 30 deg plus the head's 15
  EXPECT_EQ(got[0].stamp_us, 1'033'000);
  loaded.module->tick(bus, 1'066'000);  // no new frame: nothing new
  EXPECT_EQ(got.size(), 1u);
  bus.publish("natlm/pose", poseWithSigma(0.8));  // unsure: no bands go out
  bus.publish("natlm/camera", s.frame(1'100'000, 0.0f));
  loaded.module->tick(bus, 1'100'000);
  EXPECT_EQ(got.size(), 1u);
  loaded.module.reset();
}

TEST(LandmarksModule, AMapRoundTripsAndABadOneIsNamedWithItsLine) {
  const testsupport::ScratchDir scratch;
  const fs::path d = scratch.path();
  std::vector<landmarks::Landmark> map(2);
  map[0].x_m = 5.5;
  map[0].y_m = -1.25;
  map[0].kind = landmarks::FeatureKind::kLeftEdge;
  map[0].y = 200.0f;
  map[0].support = 3;
  map[1].x_m = -6.0;
  map[1].y_m = 2.0;
  map[1].cov = {0.01, 0.0, 0.02};
  map[1].support = 1;
  const std::string path = (d / "map.csv").string();
  landmarks::saveLandmarkMap(map, path);
  const auto back = landmarks::loadLandmarkMap(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_DOUBLE_EQ(back[0].x_m, 5.5);
  EXPECT_EQ(back[0].kind, landmarks::FeatureKind::kLeftEdge);
  EXPECT_EQ(back[0].support, 3);
  EXPECT_DOUBLE_EQ(back[1].cov[2], 0.02);
  // The module loads it (the landmarks with enough support: config/landmarks.yml min_support 2).
  auto loaded = runtime::createModule("landmarks", {NATLM_PLUGIN_DIR}, moduleConfig(path), {0, 3});
  loaded.module.reset();
  std::ofstream(d / "bad.csv") << "x_m,y_m,kind,y,u,v,y2,u2,v2,cov_xx,cov_xy,cov_yy,support\n"
                               << "1,2,centre,1,1,1,1,1,1,0,0,0,1\n1,2,blob,1,1,1,1,1,1,0,0,0,1\n";
  try {
    (void)landmarks::loadLandmarkMap((d / "bad.csv").string());
    FAIL() << "an unknown kind was accepted";
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("blob"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace natlm
