// frame_recorder: a diagnostic for practice games. Writes one camera frame (natlm/camera) every
// period_s seconds, with its kinematic horizon and detector boxes, into a new dataset folder
// (dataset::DatasetRecorder: frames.csv, ground truth empty) until max_frames are written. Afterwards
// `natlm locate` and `natlm evaluate --plots --ring` show what the heading module saw and found in
// them (docs/evaluate.md, "Frames without ground truth"). Writing a PNG takes milliseconds and
// allocates: load it for practice, not for a match.
#include <cstdio>
#include <optional>

#include "natlm/core/config.hpp"
#include "natlm/dataset/dataset_writer.hpp"
#include "natlm/interfaces/plugin.hpp"

namespace natlm::runtime {

class FrameRecorderModule final : public Module {
 public:
  explicit FrameRecorderModule(const Config& c)
      : dir_(c.path("dir")),
        period_us_(static_cast<std::int64_t>(c.number("period_s", 0.01, 3600.0) * 1e6)),
        max_frames_(c.integer("max_frames", 1, 100000)) {
    info_ = ModuleInfo{"frame_recorder",
                       "0.1.0",
                       {port<CameraFrame>("natlm/camera", "camera frames (in-process)")},
                       {},
                       {{"dir", "path", 0, 0, "a new folder the frames are written to as a dataset"},
                        {"period_s", "s", 0.01, 3600.0, "one frame per this many seconds of frame stamps"},
                        {"max_frames", "", 1, 100000, "frames written at most"}}};
  }
  [[nodiscard]] const ModuleInfo& info() const override { return info_; }
  void connect(Bus& bus) override {
    bus.subscribe<CameraFrame>("natlm/camera", [this](const CameraFrame& f) { onFrame(f); });
  }
  void tick(Bus&, std::int64_t) override {}

 private:
  void onFrame(const CameraFrame& f) {
    if (stopped_ || (written_ > 0 && f.stamp_us - last_us_ < period_us_)) return;
    try {
      if (!files_) files_.emplace(dir_, "frame_recorder", f.intrinsics);
      files_->addFrame(f);
    } catch (const std::invalid_argument& e) {  // this frame cannot be written: the next may
      std::fprintf(stderr, "frame_recorder: frame at %lld us not written: %s\n",
                   static_cast<long long>(f.stamp_us), e.what());
      return;
    } catch (const std::exception& e) {  // the folder: stop, what is written stays
      std::fprintf(stderr, "frame_recorder: stopped after %d frames: %s\n", written_, e.what());
      stopped_ = true;
      return;
    }
    last_us_ = f.stamp_us;
    if (++written_ >= max_frames_) {
      stopped_ = true;
      std::fprintf(stderr, "frame_recorder: %d frames written to %s\n", written_, dir_.c_str());
    }
  }

  ModuleInfo info_;
  std::string dir_;
  std::int64_t period_us_;
  int max_frames_;
  std::optional<dataset::DatasetRecorder> files_;
  std::int64_t last_us_ = 0;
  int written_ = 0;
  bool stopped_ = false;
};

}  // namespace natlm::runtime

NATLM_REGISTER_MODULE(natlm::runtime::FrameRecorderModule, "frame_recorder", "0.1.0");
