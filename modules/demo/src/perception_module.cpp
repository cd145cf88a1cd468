#include "natlm/demo/perception_module.hpp"

#include <algorithm>
#include <cmath>

#include "natlm/dataset/occluder_boxes.hpp"
#include "natlm/horizon/frame_from_mat.hpp"
#include "natlm/sim/camera_model.hpp"
#include "natlm/sim/dataset_writer.hpp"
#include "natlm/sim/detector.hpp"

namespace natlm::demo {

const ModuleInfo& PerceptionModule::info() const {
  static constexpr ModuleInfo kInfo{"perception", "0.1.0", "", "", {}, {}, {}};
  return kInfo;
}

PerceptionModule::PerceptionModule(const sim::World& world, const sim::SimParams& params, std::uint8_t player,
                                   double band_half_px, std::uint64_t seed, int max_occluders)
    : params_(params),
      renderer_(world, params.camera, max_occluders),
      truth_(world),
      rng_(seed),
      detectorRng_(sim::subSeed(seed, 7)),
      player_(player),
      band_half_px_(band_half_px) {
  occluders_.reserve(static_cast<std::size_t>(std::max(0, max_occluders)));
}

void PerceptionModule::setPose(const sim::RobotPose& camera, double head_yaw_deg,
                               const std::vector<sim::Occluder>& occluders) {
  pose_ = sim::withHeight(camera, params_.camera);
  head_yaw_deg_ = head_yaw_deg;
  renderer_.setOccluders(occluders);
  occluders_.assign(occluders.begin(), occluders.end());
  have_pose_ = true;
}

void PerceptionModule::tick(Bus& bus, std::int64_t now_us) {
  if (!have_pose_) return;
  have_pose_ = false;
  const HorizonLine line = sim::kinematicHorizon(params_.camera, pose_, params_.horizon.pitch_sigma_deg,
                                                 params_.horizon.roll_sigma_deg, rng_);
  // The sampler reads band_half_px either side of the kinematic line, perpendicular to it: the rows
  // between the line's ends widened by that much (plus one for bilinear interpolation) suffice.
  const double lo = std::min(line.v0, line.v1) - band_half_px_ - 1.0;
  const double hi = std::max(line.v0, line.v1) + band_half_px_ + 1.0;
  const int height = params_.camera.intr.height;
  const int v_min = std::clamp(static_cast<int>(std::floor(lo)), 0, height - 1);
  const int v_max = std::clamp(static_cast<int>(std::ceil(hi)), 0, height - 1);
  const sim::Effects fx = sim::drawEffects(params_.effects, rng_);
  const cv::Mat& img = renderer_.renderRows(pose_, v_min, v_max, fx, rng_);
  CameraFrame frame = horizon::frameFromMat(img, line, params_.camera.intr, now_us);
  frame.head_yaw_deg = static_cast<float>(head_yaw_deg_);  // (kinematics: the head's joint angle)
  frame.player = player_;
  if (params_.detector.enabled)
    dataset::setOccluders(
        sim::detectOccluders(params_.camera, pose_, occluders_, truth_, params_.detector, detectorRng_),
        frame);
  bus.publish("natlm/camera", frame);
  ++frames_;
}

}  // namespace natlm::demo
