#include "vision_heading.hpp"

#include <iostream>

#include <opencv2/core.hpp>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/occluder_boxes.hpp"
#include "natlm/heading/estimator.hpp"
#include "natlm/horizon/horizon_sampler.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/ring/ring.hpp"

namespace natlm::mhkf {

namespace {

class VisionHeading final : public HeadingSource {
 public:
  VisionHeading(const dataset::Dataset& ds, const std::string& ring_path, const std::string& method,
                const std::string& config_dir)
      : ds_(ds),
        ring_(ring::loadRing(ring_path)),
        sampler_(horizon::loadSamplerParams(Config::load(config_dir + "/horizon.yml"))),
        heading_(Config::load(config_dir + "/heading.yml")),
        estimator_(heading::makeEstimator(method, &heading_)) {
    if (const std::string m =
            ring::bandMismatch(ring_, sampler_.params().band_rows, sampler_.params().row_spacing_px);
        !m.empty())
      throw InputError(ring_path, 0, "row_offset_px", m);
    estimator_->prepare(ring_);
    scan_.reserve(sampler_.params().band_rows, sampler_.params().max_cols);
  }

  bool headingFor(std::size_t row_index, const TrackRow& /*track_row*/, std::int64_t stamp_us,
                  HeadingLikelihood& out) override {
    if (row_index >= ds_.sequence.size()) return false;
    const dataset::SequenceRow& row = ds_.sequence[row_index];
    if (!row.image) return false;
    try {
      const cv::Mat img = dataset::loadImage(ds_, *row.image, row.line, "sequence.csv");
      CameraFrame frame;
      frame.stamp_us = stamp_us;
      frame.player = static_cast<std::uint8_t>(row.robot);
      frame.image = ImageView{img.data, img.cols, img.rows, img.step, PixelFormat::kBgr8};
      frame.horizon = row.horizon;
      frame.intrinsics = ds_.camera;
      dataset::setOccluders(row.occluders, frame);  // (the sequence's occluders column, if any)
      sampler_.sample(frame, scan_);
      if (out.p.size() != static_cast<std::size_t>(HeadingLikelihood::kDefaultBins))
        out.p.assign(static_cast<std::size_t>(HeadingLikelihood::kDefaultBins), 0.0f);
      out.n_modes = 0;
      estimator_->estimate(scan_, out);
      if (out.n_modes == 0) heading::summarise(out);
      out.stamp_us = stamp_us;
      return true;
    } catch (const std::exception& e) {
      // A bad frame costs this row's heading, not the run.
      std::cerr << "natlm track: " << e.what() << "\n";
      return false;
    }
  }

 private:
  const dataset::Dataset& ds_;
  ring::Ring ring_;
  horizon::HorizonSampler sampler_;
  Config heading_;
  std::unique_ptr<heading::Estimator> estimator_;
  HorizonScan scan_;
};

}  // namespace

std::unique_ptr<HeadingSource> makeVisionHeading(const dataset::Dataset& ds, const std::string& ring_path,
                                                 const std::string& method, const std::string& config_dir) {
  return std::make_unique<VisionHeading>(ds, ring_path, method, config_dir);
}

std::vector<float> ringDistances(const std::string& ring_path) {
  return ring::loadRing(ring_path).distance_m;
}

}  // namespace natlm::mhkf
