// The ring_recorder module (ring_recorder_module.hpp).
#include "natlm/ring/ring_recorder_module.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/interfaces/plugin.hpp"

namespace natlm::ring {

RingRecorderModule::RingRecorderModule(const Config& c, const RobotIdentity&)
    : sampler_(horizon::loadSamplerParams(Config::load(c.path("horizon_config")))),
      recorder_(loadRecorderParams(Config::load(c.path("ring_config")))),
      out_(c.path("out")),
      record_dir_(c.stringOr("record_dir", "").empty() ? "" : c.path("record_dir")),
      min_step_deg_(c.number("min_step_deg", 0.5, 90.0)),
      max_pose_age_us_(static_cast<std::int64_t>(c.number("max_pose_age_s", 0.001, 10.0) * 1e6)),
      max_centre_m_(c.number("max_centre_distance_m", 0.0, 5.0)) {
  scan_.reserve(sampler_.params().band_rows, sampler_.params().max_cols);
}

void RingRecorderModule::connect(Bus& bus) {
  bus.subscribe<PoseHypotheses>("natlm/pose", [this](const PoseHypotheses& p) {
    if (p.n == 0) return;
    pose_ = *std::max_element(p.hypotheses.begin(), p.hypotheses.begin() + p.n,
                              [](const auto& a, const auto& b) { return a.weight < b.weight; });
    pose_stamp_us_ = p.stamp_us;
  });
  bus.subscribe<CameraFrame>("natlm/camera", [this](const CameraFrame& f) { onFrame(f); });
}

void RingRecorderModule::tick(Bus&, std::int64_t) {
  if (done_ || !changed_) return;
  changed_ = false;
  if (!covered_ && recorder_.frames() < recorder_.params().max_frames) return;
  RingBuildReport report;
  AlignReport aligned;
  const Ring ring = recorder_.build(&report, &aligned);
  std::string written = out_;
  try {
    saveRing(ring, out_);
  } catch (const std::exception& e) {  // a calibration is not lost to a bad path: keep it elsewhere
    written = (std::filesystem::temp_directory_path() / "natlm_ring_recovered.yml").string();
    std::fprintf(stderr, "ring_recorder: error: cannot write %s (%s); writing %s instead\n", out_.c_str(),
                 e.what(), written.c_str());
    saveRing(ring, written);
  }
  done_ = true;
  std::fprintf(stderr, "ring_recorder: wrote %s from %d frames (%.1f deg of gaps)\n", written.c_str(),
               recorder_.frames(), report.gap_bins * ring.resolution_deg);
  for (int v : unmatchedViews(aligned))
    std::fprintf(stderr,
                 "ring_recorder: warning: the frame at %.1f deg matches none of its neighbours (something "
                 "moved through it?): record that heading again\n",
                 headings_[static_cast<std::size_t>(v)]);
}

void RingRecorderModule::onFrame(const CameraFrame& f) {
  if (done_) return;
  if (!pose_ || std::llabs(f.stamp_us - pose_stamp_us_) > max_pose_age_us_) return;  // heading unknown
  if (std::hypot(pose_->x_m, pose_->y_m) > max_centre_m_) {
    if (off_centre_++ == 0)
      std::fprintf(stderr, "ring_recorder: the robot is %.2f m from the centre spot: frames not used\n",
                   std::hypot(pose_->x_m, pose_->y_m));
    return;
  }
  // The optical axis: the body's heading plus the head's yaw the frame reports.
  if (!validHeadYaw(f.head_yaw_deg)) return;
  const double heading = wrap360(static_cast<double>(pose_->theta_deg) + static_cast<double>(f.head_yaw_deg));
  for (double h : headings_)
    if (angularDistance(h, heading) < min_step_deg_) return;  // seen from here already
  try {
    sampler_.sample(f, scan_);
  } catch (const std::invalid_argument& e) {  // (no horizon in the image, bad boxes, ...)
    std::fprintf(stderr, "ring_recorder: frame at %.1f deg not kept: %s\n", heading, e.what());
    return;
  }
  if (const std::string why = recorder_.add(scan_, heading); !why.empty()) {
    std::fprintf(stderr, "ring_recorder: frame at %.1f deg not kept: %s\n", heading, why.c_str());
    return;
  }
  headings_.push_back(heading);
  changed_ = true;
  if (!record_dir_.empty()) {
    try {
      if (!files_) files_.emplace(record_dir_, "ring_recorder", f.intrinsics);
      files_->addRingFrame(f, heading);
    } catch (const std::exception& e) {  // the ring does not depend on the files: go on without them
      std::fprintf(stderr, "ring_recorder: not writing frames to %s: %s\n", record_dir_.c_str(), e.what());
      record_dir_.clear();
    }
  }
  const Coverage cov = recorder_.coverage();  // (a stitch: once per kept frame)
  covered_ = cov.missing.empty();
  std::fprintf(
      stderr,
      "ring_recorder: kept frame %d at %.1f deg, %.1f of 360 deg seen; next heading to record: %.1f deg\n",
      recorder_.frames(), heading, cov.covered_deg, cov.next_heading_deg);
}

}  // namespace natlm::ring

NATLM_REGISTER_MODULE(natlm::ring::RingRecorderModule, natlm::ring::kRingRecorderModule);
