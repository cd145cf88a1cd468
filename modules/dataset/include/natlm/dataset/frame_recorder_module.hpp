#pragma once
// frame_recorder: a diagnostic for practice games. Writes one camera frame (natlm/camera) every
// period_s seconds, with its kinematic horizon and detector boxes, into a new dataset folder
// (DatasetRecorder: frames.csv, ground truth empty) until max_frames are written. Afterwards
// `natlm locate` and `natlm evaluate --plots --ring` show what the heading module saw and found in
// them (docs/evaluate.md, "Frames without ground truth"). Writing a PNG takes milliseconds and
// allocates: load it for practice, not for a match.
#include <cstdint>
#include <optional>
#include <string>

#include "natlm/dataset/dataset_writer.hpp"
#include "natlm/interfaces/module.hpp"

namespace natlm::dataset {

inline constexpr PortInfo kFrameRecorderInputs[] = {
    port<CameraFrame>("natlm/camera", 30.0, "camera frames (in-process)")};
inline constexpr ParameterInfo kFrameRecorderParameters[] = {
    {"dir", "path", 0, 0, "a new folder the frames are written to as a dataset"},
    {"period_s", "s", 0.01, 3600.0, "one frame per this many seconds of frame stamps"},
    {"max_frames", "", 1, 100000, "frames written at most"}};
inline constexpr ModuleInfo kFrameRecorderModule{"frame_recorder",
                                                 "0.2.0",
                                                 "writes camera frames as a dataset (practice games)",
                                                 "runtime/frame_recorder.yml",
                                                 kFrameRecorderInputs,
                                                 {},
                                                 kFrameRecorderParameters};

class FrameRecorderModule final : public Module {
 public:
  FrameRecorderModule(const Config& config, const RobotIdentity& robot);
  [[nodiscard]] const ModuleInfo& info() const override { return kFrameRecorderModule; }
  void connect(Bus& bus) override;
  void tick(Bus&, std::int64_t) override {}

 private:
  void onFrame(const CameraFrame& f);

  std::string dir_;
  std::int64_t period_us_;
  int max_frames_;
  std::optional<DatasetRecorder> files_;
  std::int64_t last_us_ = 0;
  int written_ = 0;
  bool stopped_ = false;
};

}  // namespace natlm::dataset
