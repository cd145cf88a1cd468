// heading: the firmware-facing heading module. A CameraFrame in (in-process: the host hands over
// its image), the horizon band sampled at once (the image is only valid during the callback), and
// on tick the heading estimator's HeadingLikelihood out (source report, 3 and 4; the methods live
// in modules/horizon, modules/ring and modules/heading; this class is only the glue).
#include <cstdio>
#include <memory>

#include "natlm/core/config.hpp"
#include "natlm/heading/estimator.hpp"
#include "natlm/horizon/horizon_sampler.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/interfaces/plugin.hpp"
#include "natlm/ring/ring.hpp"

namespace natlm::runtime {

class HeadingModule final : public Module {
 public:
  explicit HeadingModule(const Config& c)
      : player_(static_cast<std::uint8_t>(c.integer("player", 1, 7))),
        sampler_(horizon::loadSamplerParams(Config::load(c.path("horizon_config")))),
        ring_(ring::loadRing(c.path("ring"))) {
    if (const std::string m =
            ring::bandMismatch(ring_, sampler_.params().band_rows, sampler_.params().row_spacing_px);
        !m.empty())
      throw ConfigError(c.path("ring") + ": " + m);
    const Config heading_cfg = Config::load(c.path("heading_config"));
    estimator_ = heading::makeEstimator(c.string("method"), &heading_cfg);
    estimator_->prepare(ring_);
    const int bins = heading_cfg.integer("bins", 8, 3600);
    out_.p.resize(static_cast<std::size_t>(bins));
    scan_.reserve(sampler_.params().band_rows, sampler_.params().max_cols);
    info_ = ModuleInfo{
        "heading",
        "0.1.0",
        {port<CameraFrame>("natlm/camera", "camera frame with the kinematic horizon (in-process)")},
        {port<HeadingLikelihood>("natlm/heading", "distribution over the centre-heading")},
        {{"player", "", 1, 7, "player number written into the output"},
         {"method", "", 0, 0, "estimator: binning | xcorr | default"},
         {"ring", "path", 0, 0, "ring file recorded on the centre spot"},
         {"horizon_config", "path", 0, 0, "horizon sampler parameters (config/horizon.yml)"},
         {"heading_config", "path", 0, 0, "estimator parameters (config/heading.yml)"}}};
  }
  [[nodiscard]] const ModuleInfo& info() const override { return info_; }
  void connect(Bus& bus) override {
    bus.subscribe<CameraFrame>("natlm/camera", [this](const CameraFrame& f) {
      // (a head yaw kinematics cannot have: the output could not be related to the body)
      const char* why =
          !validHeadYaw(f.head_yaw_deg) ? "head yaw outside -180..180" : sampler_.trySample(f, scan_);
      if (why != nullptr) {  // no output this cycle (looking down at the ball: no horizon in view)
        fresh_ = false;      // (nor for an earlier frame not yet estimated: the scan is this one's now)
        noteBadFrame(why, f.stamp_us);
        return;
      }
      stamp_us_ = f.stamp_us;
      camera_yaw_deg_ = f.head_yaw_deg;
      fresh_ = true;
    });
  }
  void tick(Bus& bus, std::int64_t) override {
    if (!fresh_) return;
    fresh_ = false;
    estimator_->estimate(scan_, out_);
    out_.stamp_us = stamp_us_;
    out_.player = player_;
    out_.camera_yaw_deg = camera_yaw_deg_;
    bus.publish("natlm/heading", out_);
  }
  /// Frames without a horizon, or with an impossible head yaw.
  [[nodiscard]] std::uint64_t badFrames() const { return bad_frames_; }

 private:
  // Says why a frame gave no output: at its first frame, then at most every 30 s (frame stamps) with
  // the count since. (No allocation: the reasons are static strings.)
  void noteBadFrame(const char* why, std::int64_t stamp_us) {
    ++bad_frames_;
    if (reported_ != 0 && stamp_us - reported_us_ < 30'000'000) return;
    std::fprintf(stderr, "heading: frame not used: %s (%llu frames without output so far)\n", why,
                 static_cast<unsigned long long>(bad_frames_));
    reported_us_ = stamp_us;
    ++reported_;
  }

  ModuleInfo info_;
  std::uint8_t player_;
  horizon::HorizonSampler sampler_;
  ring::Ring ring_;
  std::unique_ptr<heading::Estimator> estimator_;
  HorizonScan scan_;
  HeadingLikelihood out_;
  std::int64_t stamp_us_ = 0;
  float camera_yaw_deg_ = 0.0f;
  bool fresh_ = false;
  std::uint64_t bad_frames_ = 0, reported_ = 0;
  std::int64_t reported_us_ = 0;
};

}  // namespace natlm::runtime

NATLM_REGISTER_MODULE(natlm::runtime::HeadingModule, "heading", "0.1.0");
