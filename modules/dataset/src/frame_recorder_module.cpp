// The frame_recorder module (frame_recorder_module.hpp).
#include "natlm/dataset/frame_recorder_module.hpp"

#include <cstdio>

#include "natlm/core/config.hpp"
#include "natlm/interfaces/plugin.hpp"

namespace natlm::dataset {

FrameRecorderModule::FrameRecorderModule(const Config& c, const RobotIdentity&)
    : dir_(c.path("dir")),
      period_us_(static_cast<std::int64_t>(c.number("period_s", 0.01, 3600.0) * 1e6)),
      max_frames_(c.integer("max_frames", 1, 100000)) {}

void FrameRecorderModule::connect(Bus& bus) {
  bus.subscribe<CameraFrame>("natlm/camera", [this](const CameraFrame& f) { onFrame(f); });
}

void FrameRecorderModule::onFrame(const CameraFrame& f) {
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

}  // namespace natlm::dataset

NATLM_REGISTER_MODULE(natlm::dataset::FrameRecorderModule, natlm::dataset::kFrameRecorderModule);
