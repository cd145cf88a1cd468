#pragma once
// PerceptionModule: the simulated camera of one robot. Renders only the band of rows around the
// kinematic horizon that the horizon sampler reads (sim Renderer::renderRows, pixel-identical to a
// crop of the full frame) for the robot's true camera pose, draws the kinematic horizon with the
// joint-angle error (source report, section 5: horizon error) and publishes a CameraFrame on
// natlm/camera (in-process: the image is the renderer's buffer, valid during the publish).
//
// With the simulator's detector on (sim.yml `detector`), the frame carries the boxes a framework's
// robot and person detector would report (CameraFrame::occluders), which the horizon sampler ignores.
//
//   inputs:  the robot's camera pose and its teammates' positions (setPose, from the match)
//   outputs: CameraFrame on natlm/camera
#include <cstdint>
#include <vector>

#include "natlm/interfaces/module.hpp"
#include "natlm/sim/ground_truth.hpp"
#include "natlm/sim/renderer.hpp"
#include "natlm/sim/sim_config.hpp"

namespace natlm::demo {

class PerceptionModule final : public Module {
 public:
  /// `band_half_px`: half height of the sampler's band (rows around the kinematic line), pixels.
  PerceptionModule(const sim::World& world, const sim::SimParams& params, std::uint8_t player, double band_half_px,
                   std::uint64_t seed, int max_occluders = 8);

  [[nodiscard]] const ModuleInfo& info() const override;
  void connect(Bus&) override {}
  /// Renders the band for the pose set last and publishes the frame (stamped `now_us`).
  void tick(Bus& bus, std::int64_t now_us) override;

  /// The camera pose of this frame, the head's yaw against the body (what the frame reports from
  /// kinematics) and the other robots to draw (copied into reserved capacity).
  void setPose(const sim::RobotPose& camera, double head_yaw_deg,
               const std::vector<sim::Occluder>& occluders);
  [[nodiscard]] std::uint64_t framesPublished() const { return frames_; }

 private:
  sim::SimParams params_;
  sim::Renderer renderer_;
  sim::StaticWorld truth_;  // what hides a robot from the detector
  sim::Rng rng_, detectorRng_;
  std::vector<sim::Occluder> occluders_;
  std::uint8_t player_;
  double band_half_px_;
  sim::RobotPose pose_;
  double head_yaw_deg_ = 0.0;
  bool have_pose_ = false;
  std::uint64_t frames_ = 0;
};

}  // namespace natlm::demo
