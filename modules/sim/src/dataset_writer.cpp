#include "natlm/sim/dataset_writer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "natlm/core/angles.hpp"
#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/dataset_writer.hpp"
#include "natlm/sim/detector.hpp"
#include "natlm/sim/ground_truth.hpp"
#include "natlm/sim/renderer.hpp"

namespace natlm::sim {
namespace fs = std::filesystem;

std::uint64_t subSeed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::string fmt3(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  std::string s(buf);
  if (s == "-0.000") s = "0.000";
  return s;
}

std::string fmtDeg(double deg) {
  const std::string s = fmt3(wrap360(deg));
  return s == "360.000" ? "0.000" : s;
}

namespace {

std::string horizonCells(const HorizonLine& h) {
  return fmt3(h.u0) + "," + fmt3(h.v0) + "," + fmt3(h.u1) + "," + fmt3(h.v1);
}

// The pose the joint angles report: `pose` with the horizon error's fixed offsets (sim_config.hpp),
// their signs, when random, from a stream of their own (frame `index`), so nothing else changes.
RobotPose offsetPose(const RobotPose& pose, const HorizonErrorParams& h, std::uint64_t seed, int index) {
  RobotPose p = pose;
  double sp = 1.0, sr = 1.0;
  if (h.offset_random_sign) {
    Rng signs(subSeed(seed, 9000000ULL + static_cast<std::uint64_t>(index)));
    sp = signs.chance(0.5) ? 1.0 : -1.0;
    sr = signs.chance(0.5) ? 1.0 : -1.0;
  }
  p.pitch_deg += sp * h.pitch_offset_deg;
  p.roll_deg += sr * h.roll_offset_deg;
  return p;
}

}  // namespace

void writeRingFrames(const World& world, const SimParams& params, std::uint64_t seed,
                     const std::string& dir) {
  fs::create_directories(fs::path(dir) / "images");
  Renderer renderer(world, params.camera);
  renderer.setDistortion(params.effects.distortion_k1);
  AtomicFile csv_file((fs::path(dir) / "ring_frames.csv").string());
  std::ostream& csv = csv_file.stream();
  const bool boxes = params.detector.enabled;
  csv << "image,u0,v0,u1,v1,x,y,heading_deg" << (boxes ? ",occluders" : "") << "\n";
  const StaticWorld truth(world);
  const int n = static_cast<int>(std::lround(360.0 / params.ring_step_deg));
  const double half_fov = params.camera.hfovDeg() / 2.0;
  for (int i = 0; i < n; ++i) {
    Rng rng(subSeed(seed, 1000000ULL + static_cast<std::uint64_t>(i)));
    RobotPose pose;
    pose.heading_deg = wrap360(i * params.ring_step_deg - half_fov);  // the left border faces i * step
    pose.height_m = params.camera.intr.height_m;
    std::vector<Occluder> occluders;
    if (params.effects.ring_occluders) {
      occluders = placeOccluders(world, rng, 0.0, 0.0);
      renderer.setOccluders(occluders);
    }
    const Effects fx = drawEffects(params.effects, rng, true);
    char name[64];
    std::snprintf(name, sizeof name, "images/ring_%02d.png", i);
    writePng((fs::path(dir) / name).string(), renderer.render(pose, fx, rng));
    HorizonLine horizon = trueHorizon(params.camera, pose);
    if (params.horizon.on_ring_frames) {  // (its own streams: the images stay the same)
      Rng err(subSeed(seed, 9500000ULL + static_cast<std::uint64_t>(i)));
      horizon = kinematicHorizon(params.camera, offsetPose(pose, params.horizon, seed, 100000 + i),
                                 params.horizon.pitch_sigma_deg, params.horizon.roll_sigma_deg, err);
    }
    csv << name << "," << horizonCells(horizon) << ",0.000,0.000," << fmtDeg(pose.heading_deg);
    if (boxes)
      csv << ","
          << detectorCell(params.camera, pose, occluders, truth, params.detector,
                          subSeed(seed, 8000000ULL + static_cast<std::uint64_t>(i)));
    csv << "\n";
  }
  csv_file.commit();
  writeSurroundings(world, params.camera.intr.height_m, 0.25, (fs::path(dir) / "surroundings.csv").string());
}

void writeSurroundings(const World& world, double height_m, double step_deg, const std::string& path) {
  const StaticWorld truth(world);
  AtomicFile csv_file(path);
  std::ostream& csv = csv_file.stream();
  csv << "bearing_deg,distance_m\n";
  const int n = static_cast<int>(std::lround(360.0 / step_deg));
  for (int k = 0; k < n; ++k) {
    const double b = k * step_deg;
    const double d = truth.rangeFromCentre(b, height_m);
    csv << fmtDeg(b) << "," << (std::isfinite(d) && d > 0.0 ? fmt3(d) : std::string("")) << "\n";
  }
  csv_file.commit();
}

void writeFramesDataset(const World& world, const SimParams& params, const FramesOptions& opt,
                        const std::string& dir) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "images", ec);
  if (ec) throw InputError(dir, 0, "", "cannot create the output folder: " + ec.message());
  dataset::writeDatasetYml((fs::path(dir) / "dataset.yml").string(), opt.name, params.camera.intr,
                           world.field.length_m, world.field.width_m);
  writeRingFrames(world, params, opt.seed, dir);
  Renderer renderer(world, params.camera);
  renderer.setDistortion(params.effects.distortion_k1);
  const StaticWorld truth(world);
  const std::string csv_path = (fs::path(dir) / "frames.csv").string();
  AtomicFile csv_file(csv_path);  // (renamed into place after the last frame: all or nothing)
  std::ostream& csv = csv_file.stream();
  const bool boxes = params.detector.enabled;
  csv << "image,u0,v0,u1,v1,x,y,heading_deg,pitch_deg,roll_deg,centre_heading_deg"
      << (boxes ? ",occluders" : "") << "\n";
  for (int i = 0; i < opt.frames; ++i) {
    Rng rng(subSeed(opt.seed, static_cast<std::uint64_t>(i)));
    const RobotPose pose = drawPose(params, world.field, rng);
    const std::vector<Occluder> occluders = placeOccluders(world, rng, pose.x_m, pose.y_m);
    renderer.setOccluders(occluders);
    const Effects fx = drawEffects(params.effects, rng);
    const HorizonLine kin =
        kinematicHorizon(params.camera, offsetPose(pose, params.horizon, opt.seed, i),
                         params.horizon.pitch_sigma_deg, params.horizon.roll_sigma_deg, rng);
    char name[64];
    std::snprintf(name, sizeof name, "images/frame_%04d.png", i);
    writePng((fs::path(dir) / name).string(), renderer.render(pose, fx, rng));
    csv << name << "," << horizonCells(kin) << "," << fmt3(pose.x_m) << "," << fmt3(pose.y_m) << ","
        << fmtDeg(pose.heading_deg) << "," << fmt3(pose.pitch_deg) << "," << fmt3(pose.roll_deg) << ","
        << fmtDeg(truth.centreHeading(pose));
    if (boxes)  // (the detector's own draws: the frames are the same with or without it)
      csv << ","
          << detectorCell(params.camera, pose, occluders, truth, params.detector,
                          subSeed(opt.seed, 7000000ULL + static_cast<std::uint64_t>(i)));
    csv << "\n";
    csv_file.check();
    if (opt.on_frame) opt.on_frame();
  }
  csv_file.commit();
}

}  // namespace natlm::sim
