// A firmware's cycle over the installed natlm: a runtime::Host loads the heading, mhkf and
// team_summary plugins from the installed plugin folder with the installed module configs, the
// firmware publishes its camera frames, odometry and field features on the host's bus, and
// receives the filter's PoseHypotheses (verified) and the team summaries. Exits non-zero on failure.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "natlm/ring/ring.hpp"
#include "natlm/runtime/host.hpp"

namespace fs = std::filesystem;
using namespace natlm;

int main() {
  const fs::path dir = fs::temp_directory_path() / ("natlm_consumer_pipeline_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // A ring with colour cycles around the field (what a calibration would record), and the heading
  // module's config naming it and the installed sampler and estimator parameters.
  ring::Ring r;
  r.resolution_deg = 0.25;
  r.bins = 1440;
  r.rows = 1;
  r.row_offset_px = {0.0f};
  for (int k = 0; k < r.bins; ++k) {
    const double a = k * 0.25 * 3.14159265358979 / 180.0;
    r.y.push_back(static_cast<float>(128 + 90 * std::sin(3 * a)));
    r.u.push_back(static_cast<float>(128 + 40 * std::cos(2 * a)));
    r.v.push_back(static_cast<float>(128 + 30 * std::sin(5 * a)));
  }
  r.weight.assign(static_cast<std::size_t>(r.bins), 1.0f);
  r.stability.assign(static_cast<std::size_t>(r.bins), 1.0f);
  ring::saveRing(r, (dir / "ring.yml").string());
  const std::string config_dir = NATLM_CONFIG_DIR;
  std::ofstream(dir / "heading.yml") << "%YAML:1.0\n---\nmethod: xcorr\nring: ring.yml\nhorizon_config: \""
                                     << config_dir << "/horizon.yml\"\nheading_config: \"" << config_dir
                                     << "/heading.yml\"\n";

  runtime::HostConfig c;
  c.robot = {0, 2};
  c.plugin_dirs = {NATLM_PLUGIN_DIR};  // the installed plugins (natlm_PLUGIN_DIR of find_package)
  c.verify.known_players = 0xFEu;
  c.modules = {{"heading", "heading", dir / "heading.yml", 30.0, 0.0, {}, {}},
               {"mhkf", "mhkf", fs::path(config_dir) / "runtime/mhkf.yml", 30.0, 0.0, {}, {}},
               {"team", "team_summary", fs::path(config_dir) / "runtime/team_summary.yml", 10.0, 0.0, {}, {}}};
  int poses = 0, bad = 0, summaries = 0;
  {
    runtime::Host host(c);
    host.bus().subscribe<PoseHypotheses>("natlm/pose", [&](const PoseHypotheses& p) {
      ++poses;
      if (verify(p, VerifyContext{}) != nullptr || p.player != 2 || p.n < 1) ++bad;
    });
    host.bus().subscribe<TeamSummary>("natlm/team/summary", [&](const TeamSummary&) { ++summaries; });
    constexpr int kW = 320, kH = 240;
    std::vector<unsigned char> img(static_cast<std::size_t>(kW * kH * 3));
    for (int v = 0; v < kH; ++v)
      for (int u = 0; u < kW; ++u)
        for (int ch = 0; ch < 3; ++ch)
          img[static_cast<std::size_t>((v * kW + u) * 3 + ch)] = static_cast<unsigned char>((u * (ch + 1) * 3) % 256);
    for (int k = 0; k < 60; ++k) {  // two seconds of a 30 Hz cycle
      const std::int64_t now_us = 1'000'000 + k * 33'333;
      CameraFrame f;
      f.stamp_us = now_us;
      f.player = 2;
      f.image = ImageView{img.data(), kW, kH, static_cast<std::size_t>(kW * 3), PixelFormat::kBgr8};
      f.horizon = HorizonLine{0.0, 120.0, 319.0, 120.0};
      f.intrinsics = CameraIntrinsics{kW, kH, 300.0, 300.0, 159.5, 119.5, 0.5};
      host.bus().publish("natlm/camera", f);
      host.bus().publish("natlm/odometry", Odometry{0.005, 0.0, 0.1, now_us, 2});
      FieldFeatures ff;
      ff.stamp_us = now_us;
      ff.n = 1;
      ff.features[0] = FieldFeature{FieldFeatureKind::kCentreCircle, 2.0, 0.0, 0.05, 1.0};
      host.bus().publish("natlm/features", ff);
      host.step(now_us);
    }
  }
  fs::remove_all(dir);
  std::printf("consumer pipeline: %d PoseHypotheses (%d failed verify), %d team summaries\n", poses, bad, summaries);
  return poses >= 55 && bad == 0 && summaries >= 1 ? 0 : 1;
}
