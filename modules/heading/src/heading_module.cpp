// The heading module (heading_module.hpp): sampling in the camera callback, estimating on tick.
#include "natlm/heading/heading_module.hpp"

#include <cstdio>

#include "natlm/core/config.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/interfaces/plugin.hpp"

namespace natlm::heading {

HeadingModule::HeadingModule(const Config& c, const RobotIdentity& robot)
    : player_(robot.player),
      sampler_(horizon::loadSamplerParams(Config::load(c.path("horizon_config")))),
      ring_(ring::loadRing(c.path("ring"))) {
  if (const std::string m =
          ring::bandMismatch(ring_, sampler_.params().band_rows, sampler_.params().row_spacing_px);
      !m.empty())
    throw ConfigError(c.path("ring") + ": " + m);
  const Config heading_cfg = Config::load(c.path("heading_config"));
  estimator_ = makeEstimator(c.string("method"), &heading_cfg);
  // The scan's row offsets are reference pixels (horizon.yml reference_focal_px), or the camera's
  // own when there is no reference: then set from the first frame's intrinsics.
  if (sampler_.params().reference_focal_px > 0.0) estimator_->setRowFocalPx(sampler_.params().reference_focal_px);
  else row_focal_pending_ = true;
  estimator_->prepare(ring_);
  const int bins = heading_cfg.integer("bins", 8, 3600);
  out_.p.resize(static_cast<std::size_t>(bins));
  scan_.reserve(sampler_.params().band_rows, sampler_.params().max_cols);
}

void HeadingModule::connect(Bus& bus) {
  bus.subscribe<CameraFrame>("natlm/camera", [this](const CameraFrame& f) {
    // (a head yaw kinematics cannot have: the output could not be related to the body)
    const char* why =
        !validHeadYaw(f.head_yaw_deg) ? "head yaw outside -180..180" : sampler_.trySample(f, scan_);
    if (why != nullptr) {  // no output this cycle (looking down at the ball: no horizon in view)
      fresh_ = false;      // (nor for an earlier frame not yet estimated: the scan is this one's now)
      noteBadFrame(why, f.stamp_us);
      return;
    }
    if (row_focal_pending_ && f.intrinsics.fx > 0.0) {  // (once: the camera does not change)
      estimator_->setRowFocalPx(f.intrinsics.fx);
      row_focal_pending_ = false;
    }
    stamp_us_ = f.stamp_us;
    camera_yaw_deg_ = f.head_yaw_deg;
    fresh_ = true;
  });
}

void HeadingModule::tick(Bus& bus, std::int64_t) {
  if (!fresh_) return;
  fresh_ = false;
  estimator_->estimate(scan_, out_);
  out_.stamp_us = stamp_us_;
  out_.player = player_;
  out_.camera_yaw_deg = camera_yaw_deg_;
  bus.publish("natlm/heading", out_);
}

// Says why a frame gave no output: at its first frame, then at most every 30 s (frame stamps) with
// the count since. (No allocation: the reasons are static strings.)
void HeadingModule::noteBadFrame(const char* why, std::int64_t stamp_us) {
  ++bad_frames_;
  if (reported_ != 0 && stamp_us - reported_us_ < 30'000'000) return;
  std::fprintf(stderr, "heading: frame not used: %s (%llu frames without output so far)\n", why,
               static_cast<unsigned long long>(bad_frames_));
  reported_us_ = stamp_us;
  ++reported_;
}

}  // namespace natlm::heading

NATLM_REGISTER_MODULE(natlm::heading::HeadingModule, natlm::heading::kHeadingModule);
