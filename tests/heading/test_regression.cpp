// Accuracy regression on a small simulated dataset (the project's own simulator, lab preset): generous
// floors, so the test catches a broken estimator, not a slightly worse one. The figures themselves
// come from natlm evaluate and the benchmark (README, "Figures").
#include <gtest/gtest.h>

#include <filesystem>

#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/heading/estimator.hpp"
#include "natlm/horizon/frame_from_mat.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/sim/dataset_writer.hpp"
#include "natlm/sim/sim_config.hpp"
#include "natlm/sim/world.hpp"
#include "scratch.hpp"
#include "synthetic.hpp"

using namespace natlm;

TEST(HeadingRegression, DefaultBeatsTheReportOnASimulatedLab) {
  const std::string cfgDir = std::string(NATLM_SOURCE_DIR) + "/config";
  const natlm::testsupport::ScratchDir scratch;
  const std::filesystem::path dir = scratch.path();
  sim::FramesOptions opt;
  opt.seed = 7;
  opt.frames = 40;
  sim::writeFramesDataset(sim::presetWorld("lab", cfgDir),
                          sim::loadSimParams(sim::defaultSimParamsPath(cfgDir)), opt, dir.string());
  const auto ds = dataset::loadDataset(dir.string());
  ASSERT_EQ(ds.frames.size(), 40u);
  const horizon::HorizonSampler sampler(horizon::loadSamplerParams(Config::load(cfgDir + "/horizon.yml")));
  std::vector<HorizonScan> calib(ds.ring_frames.size());
  std::vector<ring::CalibrationView> views;
  for (std::size_t i = 0; i < ds.ring_frames.size(); ++i) {
    const auto& rf = ds.ring_frames[i];
    const cv::Mat img = dataset::loadImage(ds, rf.image, rf.line, "ring_frames.csv");
    sampler.sample(horizon::frameFromMat(img, rf.horizon, ds.camera), calib[i]);
    views.push_back({&calib[i], rf.heading_deg});
  }
  const auto ring = ring::buildRing(views, 0.25);
  const Config headingCfg = Config::load(cfgDir + "/heading.yml");
  auto xcorr = heading::makeEstimator("xcorr", &headingCfg);
  auto def = heading::makeEstimator("default", &headingCfg);
  xcorr->prepare(ring);
  def->prepare(ring);
  int hitsX = 0, hitsD = 0;
  double nllD = 0.0;
  HorizonScan scan;
  HeadingLikelihood h;
  for (const auto& fr : ds.frames) {
    const cv::Mat img = dataset::loadImage(ds, fr.image, fr.line, "frames.csv");
    sampler.sample(horizon::frameFromMat(img, fr.horizon, ds.camera), scan);
    const double truth = *fr.centre_heading_deg;
    h.p.assign(360, 0.0f);
    xcorr->estimate(scan, h);
    hitsX += angularDistance(test::argmax(h.p), truth) <= 5.0;
    h.p.assign(360, 0.0f);
    def->estimate(scan, h);
    hitsD += angularDistance(test::argmax(h.p), truth) <= 5.0;
    nllD -= std::log(
        std::max(1e-12, static_cast<double>(h.p[static_cast<std::size_t>(std::lround(truth)) % 360])));
  }
  std::filesystem::remove_all(dir);
  // Measured when written: xcorr about 45-55% and default about 75-85% on such sets.
  EXPECT_GE(hitsD, 24) << "default found " << hitsD << " of 40";
  EXPECT_GE(hitsD, hitsX + 6) << "default " << hitsD << " vs xcorr " << hitsX;
  EXPECT_LT(nllD / 40.0, 4.0);  // uniform: ln 360 = 5.89
}
