#pragma once
// ring_recorder: calibrating a ring from the firmware host (natlm run), for calibration runs only.
// CameraFrames in (natlm/camera, in-process) and the robot's pose (natlm/pose: during calibration
// the firmware's yaw since the robot was put down on the centre spot facing +x, as one hypothesis at
// 0, 0). A frame whose optical axis points at least min_step_deg from every kept frame's is sampled
// and kept (RingRecorder), and written as a dataset when record_dir is set (DatasetRecorder); once
// the kept frames cover the circle (or the recorder is full) the ring is registered, stitched and
// saved to `out`. Progress goes to stderr. It allocates as it keeps frames: not a module for the
// match.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "natlm/dataset/dataset_writer.hpp"
#include "natlm/horizon/horizon_sampler.hpp"
#include "natlm/interfaces/module.hpp"
#include "natlm/ring/ring_recorder.hpp"

namespace natlm::ring {

inline constexpr PortInfo kRingRecorderInputs[] = {
    port<CameraFrame>("natlm/camera", 30.0, "camera frames on the centre spot (in-process)"),
    port<PoseHypotheses>("natlm/pose", 30.0, "the robot's heading while it turns (the top hypothesis)")};
inline constexpr ParameterInfo kRingRecorderParameters[] = {
    {"out", "path", 0, 0, "ring file written once the frames cover the circle"},
    {"record_dir", "path", 0, 0, "optional: a new folder the kept frames are written to as a dataset"},
    {"horizon_config", "path", 0, 0, "horizon sampler parameters (config/horizon.yml)"},
    {"ring_config", "path", 0, 0, "ring parameters (config/ring.yml: resolution, registration)"},
    {"min_step_deg", "deg", 0.5, 90.0,
     "a frame is kept when its optical axis is this far from every kept one's"},
    {"max_pose_age_s", "s", 0.001, 10.0, "the pose must be at most this far from the frame in time"},
    {"max_centre_distance_m", "m", 0.0, 5.0, "frames taken farther from the centre spot are not used"}};
inline constexpr ModuleInfo kRingRecorderModule{"ring_recorder",
                                                "0.2.0",
                                                "records a ring on the centre spot (calibration runs)",
                                                "runtime/ring_recorder.yml",
                                                kRingRecorderInputs,
                                                {},
                                                kRingRecorderParameters};

class RingRecorderModule final : public Module {
 public:
  RingRecorderModule(const Config& config, const RobotIdentity& robot);
  [[nodiscard]] const ModuleInfo& info() const override { return kRingRecorderModule; }
  void connect(Bus& bus) override;
  void tick(Bus& bus, std::int64_t now_us) override;

 private:
  void onFrame(const CameraFrame& f);

  horizon::HorizonSampler sampler_;
  RingRecorder recorder_;
  std::string out_, record_dir_;
  double min_step_deg_;
  std::int64_t max_pose_age_us_;
  double max_centre_m_;
  std::optional<PoseHypothesis> pose_;
  std::int64_t pose_stamp_us_ = 0;
  HorizonScan scan_;
  std::vector<double> headings_;
  std::optional<dataset::DatasetRecorder> files_;
  std::uint64_t off_centre_ = 0;
  bool changed_ = false, covered_ = false, done_ = false;
};

}  // namespace natlm::ring
