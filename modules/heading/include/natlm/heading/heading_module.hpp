#pragma once
// heading: the firmware module of the heading estimate (source report, 3 and 4). A CameraFrame in,
// its horizon band sampled at once (the image is valid only during the callback), and on tick the
// estimator's HeadingLikelihood out. The methods live in modules/horizon, modules/ring and
// modules/heading; this class is only the glue.
#include <cstdint>
#include <memory>
#include <string>

#include "natlm/heading/estimator.hpp"
#include "natlm/horizon/horizon_sampler.hpp"
#include "natlm/interfaces/module.hpp"
#include "natlm/ring/ring.hpp"

namespace natlm::heading {

inline constexpr PortInfo kHeadingInputs[] = {port<CameraFrame>(
    "natlm/camera", 30.0,
    "camera frame with the kinematic horizon, the head's yaw and the detectors' boxes (in-process)")};
inline constexpr PortInfo kHeadingOutputs[] = {port<HeadingLikelihood>(
    "natlm/heading", 30.0, "distribution over the camera's centre-heading, one per usable frame")};
inline constexpr ParameterInfo kHeadingParameters[] = {
    {"method", "", 0, 0, "estimator: binning | xcorr | default"},
    {"ring", "path", 0, 0, "ring file recorded on the centre spot (natlm ring build)"},
    {"horizon_config", "path", 0, 0, "horizon sampler parameters (config/horizon.yml)"},
    {"heading_config", "path", 0, 0, "estimator parameters (config/heading.yml)"}};
inline constexpr ModuleInfo kHeadingModule{"heading",
                                           "0.2.0",
                                           "heading likelihood from the horizon of each camera frame",
                                           "runtime/heading.yml",
                                           kHeadingInputs,
                                           kHeadingOutputs,
                                           kHeadingParameters};

class HeadingModule final : public Module {
 public:
  HeadingModule(const Config& config, const RobotIdentity& robot);
  [[nodiscard]] const ModuleInfo& info() const override { return kHeadingModule; }
  void connect(Bus& bus) override;
  void tick(Bus& bus, std::int64_t now_us) override;
  /// Frames without a horizon, or with an impossible head yaw.
  [[nodiscard]] std::uint64_t badFrames() const { return bad_frames_; }

 private:
  void noteBadFrame(const char* why, std::int64_t stamp_us);

  std::uint8_t player_;
  horizon::HorizonSampler sampler_;
  ring::Ring ring_;
  std::unique_ptr<Estimator> estimator_;
  HorizonScan scan_;
  HeadingLikelihood out_;
  std::int64_t stamp_us_ = 0;
  float camera_yaw_deg_ = 0.0f;
  bool fresh_ = false;
  bool row_focal_pending_ = false;  // set the estimator's row focal length from the first frame
  std::uint64_t bad_frames_ = 0, reported_ = 0;
  std::int64_t reported_us_ = 0;
};

}  // namespace natlm::heading
