// Links the installed libraries, finds the installed config and plugins by default (no environment
// variable, no path compiled in by this project: natlm::defaultConfigDir() and
// runtime::defaultPluginDirs()), calibrates and records as a firmware does on the robot, runs the
// default estimator once and loads a plugin by name.
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "natlm/core/config.hpp"
#include "natlm/core/install_dirs.hpp"
#include "natlm/dataset/dataset_writer.hpp"
#include "natlm/heading/estimator.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/ring/ring_recorder.hpp"
#include "natlm/runtime/plugin_library.hpp"

int main() {
  // The config folder natlm finds by itself is the installed package's (NATLM_CONFIG_DIR here is
  // what find_package(natlm) said, only to compare).
  const std::string config_dir = natlm::defaultConfigDir();
  if (std::filesystem::weakly_canonical(config_dir) != std::filesystem::weakly_canonical(NATLM_CONFIG_DIR)) {
    std::printf("consumer: natlm::defaultConfigDir() is %s, not the installed %s\n", config_dir.c_str(),
                NATLM_CONFIG_DIR);
    return 1;
  }
  std::printf("consumer: config from %s\n", config_dir.c_str());
  // A plugin by name, from the default places only.
  {
    auto echo = natlm::runtime::createModule("echo", natlm::runtime::defaultPluginDirs(),
                                             natlm::Config::fromString("max_age_ms: 500\n", "echo.yml"));
    if (!echo.module || echo.module->info().name != "echo") {
      std::printf("consumer: the echo plugin did not load\n");
      return 1;
    }
    std::printf("consumer: plugin %s loaded from %s\n", std::string(echo.module->info().name).c_str(),
                echo.library ? echo.library->path().string().c_str() : "(static)");
  }
  const auto cfg = natlm::Config::load(config_dir + "/heading.yml");
  const auto hp = natlm::horizon::loadSamplerParams(natlm::Config::load(config_dir + "/horizon.yml"));
  natlm::ring::Ring ring;
  ring.bins = 360;
  ring.resolution_deg = 1.0;
  ring.rows = 1;
  ring.row_offset_px = {0.0f};
  for (int k = 0; k < 360; ++k) {
    ring.y.push_back(static_cast<float>((k * 37) % 200));
    ring.u.push_back(128.0f);
    ring.v.push_back(static_cast<float>((k * 11) % 90 + 80));
    ring.weight.push_back(1.0f);
    ring.stability.push_back(1.0f);
  }
  // Calibration as a firmware does it on the robot: two overlapping views, registered, stitched.
  natlm::HorizonScan a, b;
  for (natlm::HorizonScan* s : {&a, &b}) {
    s->resize(1, 200);
    s->row_offset_px[0] = 0.0f;
    for (int c = 0; c < 200; ++c) {
      s->bearing_deg[static_cast<std::size_t>(c)] = 30.0f - 0.3f * static_cast<float>(c);
      s->y[static_cast<std::size_t>(c)] = s->u[static_cast<std::size_t>(c)] =
          s->v[static_cast<std::size_t>(c)] = 128.0f;
      s->valid[static_cast<std::size_t>(c)] = 1;
    }
  }
  natlm::ring::RingRecorder recorder(
      natlm::ring::loadRecorderParams(natlm::Config::load(config_dir + "/ring.yml")));
  for (const auto& [scan, heading] : {std::pair{&a, 0.0}, std::pair{&b, 40.0}})
    if (const std::string why = recorder.add(*scan, heading); !why.empty()) {
      std::printf("consumer: calibration frame refused: %s\n", why.c_str());
      return 1;
    }
  const natlm::ring::Ring stitched = recorder.build();
  std::printf("consumer: calibration ring of %d bins from %d views, next heading %.1f deg\n", stitched.bins,
              recorder.frames(), recorder.nextHeadingDeg());
  // The frames themselves, written as a dataset the way a robot records them at a venue.
  const std::vector<std::uint8_t> pixels(64 * 48 * 2, 128);  // YUYV, grey
  natlm::CameraFrame frame;
  frame.image = natlm::ImageView{pixels.data(), 64, 48, 128, natlm::PixelFormat::kYuyv};
  frame.horizon = {0.0, 20.0, 63.0, 21.0};
  frame.intrinsics = {64, 48, 60.0, 60.0, 31.5, 23.5, 0.5};
  const auto dir = std::filesystem::temp_directory_path() / ("natlm_consumer_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    natlm::dataset::DatasetRecorder files(dir.string(), "consumer", frame.intrinsics);
    files.addRingFrame(frame, 0.0);
  }
  const bool recorded = std::filesystem::exists(dir / "images/ring_0000.png");
  std::filesystem::remove_all(dir);
  if (!recorded) {
    std::printf("consumer: the dataset recorder wrote no image\n");
    return 1;
  }
  auto est = natlm::heading::makeEstimator("default", &cfg);
  est->prepare(ring);
  std::printf("consumer: %s estimator ready, band of %d rows\n", std::string(est->name()).c_str(),
              hp.band_rows);
  return est->name() == "default" ? 0 : 1;
}
