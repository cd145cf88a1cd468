// A firmware's use of natlm, against the installed package (find_package(natlm)), in three parts:
//   1. calibration on the centre spot: frames of the turning robot sampled along the horizon and
//      stitched into a ring by a RingRecorder, saved as ring.yml (README "How to embed a module");
//   2. the per-frame calls of the README: HorizonSampler::trySample and Estimator::estimate on
//      frames taken elsewhere on the field, each against the true centre-heading;
//   3. the same robot through the runtime Host, which loads the installed heading, mhkf and
//      team_summary plugins: the firmware publishes camera frames, odometry and field features and
//      receives the filter's poses and the team summaries.
// The camera frames come from natlm's simulator (the lab world of the installed config): a
// firmware passes its own YUYV buffers instead. Config and plugins are found where natlm is
// installed (natlm::defaultConfigDir(), runtime::defaultPluginDirs()); nothing is set here.
// Usage: firmware_example [SCRATCH_DIR] (default: a new folder in the temporary directory; ring.yml
// and heading.yml are written there). Prints one line per step; exits 1 when a step fails.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"
#include "natlm/core/install_dirs.hpp"
#include "natlm/heading/estimator.hpp"
#include "natlm/horizon/frame_from_mat.hpp"
#include "natlm/horizon/horizon_sampler.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/ring/ring.hpp"
#include "natlm/ring/ring_recorder.hpp"
#include "natlm/runtime/host.hpp"
#include "natlm/sim/camera_model.hpp"
#include "natlm/sim/ground_truth.hpp"
#include "natlm/sim/renderer.hpp"
#include "natlm/sim/sim_config.hpp"
#include "natlm/sim/world.hpp"

namespace fs = std::filesystem;
using namespace natlm;

namespace {

constexpr std::uint8_t kPlayer = 2;

// The heading of the likelihood's most probable bin (bin k: k degrees +- half a bin).
double argmaxDeg(const HeadingLikelihood& l) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < l.p.size(); ++k)
    if (l.p[k] > l.p[best]) best = k;
  return static_cast<double>(best) * l.binWidthDeg();
}

int run(const fs::path& dir) {
  const std::string config_dir = defaultConfigDir();  // <prefix>/share/natlm/config when installed
  std::printf("firmware: config %s\n", config_dir.c_str());
  // Start-up (allocations allowed): the sampler, the recorder and the estimator with the installed
  // parameters; the simulator's camera and world stand in for the robot's camera.
  const horizon::HorizonSampler sampler(
      horizon::loadSamplerParams(Config::load(config_dir + "/horizon.yml")));
  const Config heading_config = Config::load(config_dir + "/heading.yml");
  const sim::SimParams sim_params = sim::loadSimParams(sim::defaultSimParamsPath(config_dir));
  const sim::World world = sim::presetWorld("lab", config_dir);
  const sim::StaticWorld truth(world);
  sim::Renderer camera(world, sim_params.camera);
  const CameraIntrinsics& intrinsics = sim_params.camera.intr;
  sim::Rng rng(7);
  HorizonScan scan;

  // 1. Calibration: the robot turns on the centre spot; every frame's band goes to the recorder,
  // which says where to turn next (NaN once the circle is covered).
  ring::RingRecorder recorder(ring::loadRecorderParams(Config::load(config_dir + "/ring.yml")));
  double heading_deg = 0.0;
  for (int i = 0; i < 36 && std::isfinite(heading_deg); ++i) {
    sim::RobotPose pose;
    pose.heading_deg = heading_deg;
    pose.height_m = intrinsics.height_m;
    const cv::Mat& img = camera.render(pose, sim::Effects{}, rng);
    const CameraFrame frame =
        horizon::frameFromMat(img, sim::trueHorizon(sim_params.camera, pose), intrinsics);
    if (const char* why = sampler.trySample(frame, scan)) {
      std::printf("firmware: calibration frame at %.1f deg not sampled: %s\n", heading_deg, why);
      return 1;
    }
    if (const std::string why = recorder.add(scan, heading_deg); !why.empty()) {
      std::printf("firmware: calibration frame at %.1f deg not kept: %s\n", heading_deg, why.c_str());
      return 1;
    }
    heading_deg = recorder.nextHeadingDeg();
  }
  const std::string ring_path = (dir / "ring.yml").string();
  ring::saveRing(recorder.build(), ring_path);
  std::printf("firmware: ring from %d calibration frames, %s\n", recorder.frames(), ring_path.c_str());

  // 2. The README's per-frame calls, on frames taken elsewhere on the field.
  const ring::Ring ring = ring::loadRing(ring_path);
  auto estimator = heading::makeEstimator("default", &heading_config);
  estimator->prepare(ring);  // start-up
  HeadingLikelihood likelihood;
  const sim::RobotPose poses[] = {{1.2, -0.8, 35.0, 6.0, 0.0, 0.0},  {-2.0, 1.0, 200.0, 9.0, 1.0, 0.0},
                                  {0.5, 2.0, 290.0, 4.0, -1.0, 0.0}, {-1.0, -2.5, 120.0, 7.0, 0.0, 0.0},
                                  {3.0, 0.5, 160.0, 8.0, 0.5, 0.0},  {-3.5, -0.5, 340.0, 5.0, 0.0, 0.0}};
  int within10 = 0, frames = 0;
  for (sim::RobotPose pose : poses) {
    pose.height_m = intrinsics.height_m;
    const cv::Mat& img = camera.render(pose, sim::drawEffects(sim_params.effects, rng), rng);
    // A firmware wraps its YUYV buffer (ImageView, PixelFormat::kYuyv) with the kinematic horizon.
    const CameraFrame frame =
        horizon::frameFromMat(img, sim::trueHorizon(sim_params.camera, pose), intrinsics);
    const auto t0 = std::chrono::steady_clock::now();
    if (const char* why = sampler.trySample(frame, scan)) {
      std::printf("firmware: frame %d gives no likelihood: %s\n", frames, why);
      return 1;
    }
    estimator->estimate(scan, likelihood);  // allocates nothing
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    likelihood.camera_yaw_deg = 0.0f;  // the head's yaw at capture (straight here)
    const double est = argmaxDeg(likelihood), want = truth.centreHeading(pose);
    const double err = angularDistance(est, want);
    within10 += err <= 10.0 ? 1 : 0;
    std::printf(
        "firmware: frame %d at (%.1f, %.1f) m: centre-heading %.1f deg, truth %.1f deg, error %.1f deg, "
        "confidence %.2f, %.0f us\n",
        frames++, pose.x_m, pose.y_m, est, want, err, static_cast<double>(likelihood.confidence), us);
  }
  std::printf("firmware: per-frame calls: %d of %d frames within 10 deg\n", within10, frames);

  // 3. The host: the installed plugins, the installed module configs, the ring just recorded.
  std::ofstream(dir / "heading.yml") << "%YAML:1.0\n---\nmethod: \"default\"\nring: \"" << ring_path
                                     << "\"\nhorizon_config: \"" << config_dir
                                     << "/horizon.yml\"\nheading_config: \"" << config_dir
                                     << "/heading.yml\"\n";
  runtime::HostConfig host_config;
  host_config.robot = {0, kPlayer};
  host_config.verify.known_players = 1u << kPlayer;
  host_config.modules = {
      {"heading", "heading", dir / "heading.yml", 30.0, 0.0, {}, {}},
      {"mhkf", "mhkf", fs::path(config_dir) / "runtime/mhkf.yml", 30.0, 0.0, {}, {}},
      {"team", "team_summary", fs::path(config_dir) / "runtime/team_summary.yml", 10.0, 0.0, {}, {}}};
  runtime::Host host(host_config);
  PoseHypotheses last;
  int pose_messages = 0, summaries = 0;
  host.bus().subscribe<PoseHypotheses>("natlm/pose", [&](const PoseHypotheses& p) {
    last = p;
    ++pose_messages;
  });
  host.bus().subscribe<TeamSummary>("natlm/team/summary", [&](const TeamSummary&) { ++summaries; });
  // The robot stands at (-1.5, 1.0) m and turns on the spot at 30 deg/s, from 300 deg: vision sees
  // the centre circle (at 326 deg from there) while it is within 30 deg of the optical axis. Three
  // seconds of a 30 Hz cycle.
  sim::RobotPose pose{-1.5, 1.0, 300.0, 6.0, 0.0, intrinsics.height_m};
  constexpr double kTurnDegPerFrame = 1.0;
  for (int k = 0; k < 90; ++k) {
    const std::int64_t now_us = 1'000'000 + k * 33'333;
    const cv::Mat& img = camera.render(pose, sim::drawEffects(sim_params.effects, rng), rng);
    CameraFrame frame =
        horizon::frameFromMat(img, sim::trueHorizon(sim_params.camera, pose), intrinsics, now_us);
    frame.player = kPlayer;
    host.bus().publish("natlm/camera", frame);
    host.bus().publish("natlm/odometry", Odometry{0.0, 0.0, kTurnDegPerFrame, now_us, kPlayer});
    FieldFeatures features;
    features.stamp_us = now_us;
    features.player = kPlayer;
    const double bearing = wrap180(std::atan2(-pose.y_m, -pose.x_m) * kDegPerRad - pose.heading_deg);
    if (std::fabs(bearing) < 30.0) {  // the centre circle in the camera's view
      features.n = 1;
      features.features[0] =
          FieldFeature{FieldFeatureKind::kCentreCircle, std::hypot(pose.x_m, pose.y_m), bearing, 0.1, 2.0};
    }
    host.bus().publish("natlm/features", features);
    host.step(now_us);
    pose.heading_deg = wrap360(pose.heading_deg + kTurnDegPerFrame);
  }
  if (pose_messages == 0 || last.n < 1) {
    std::printf("firmware: the host published no pose\n");
    return 1;
  }
  // The last pose message folded in the frame before the last turn.
  const PoseHypothesis& best = last.hypotheses[0];
  const double truth_theta = wrap360(pose.heading_deg - kTurnDegPerFrame);
  std::printf(
      "firmware: host: %zu modules, %d pose messages, %d team summaries; best pose (%.2f, %.2f) m "
      "%.1f deg, truth (%.2f, %.2f) m %.1f deg: position error %.2f m, heading error %.1f deg\n",
      host.moduleCount(), pose_messages, summaries, static_cast<double>(best.x_m),
      static_cast<double>(best.y_m), static_cast<double>(best.theta_deg), pose.x_m, pose.y_m, truth_theta,
      std::hypot(best.x_m - pose.x_m, best.y_m - pose.y_m), angularDistance(best.theta_deg, truth_theta));
  for (std::size_t i = 0; i < host.moduleCount(); ++i) {
    const runtime::ModuleTiming t = host.timing(i);
    std::printf("firmware: host: %s tick mean %.0f us, longest %.0f us, %llu over budget\n",
                host.moduleName(i).c_str(), t.mean_us, t.max_us,
                static_cast<unsigned long long>(t.over_budget));
  }
  return summaries > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const fs::path dir = argc > 1
                             ? fs::path(argv[1])
                             : fs::temp_directory_path() / ("natlm_firmware_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return run(dir);
  } catch (const std::exception& e) {
    std::printf("firmware: %s\n", e.what());
    return 1;
  }
}
