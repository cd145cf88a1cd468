// The full search (coarse_peaks: 0) against the default estimator as it was before the coarse-to-fine
// search and the per-ring tables (reference/, the same code in its own namespace): the same
// likelihoods bit for bit on frames of the project's own simulator. And the coarse-to-fine search
// against the full one on the same frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/heading/horizon_matcher.hpp"
#include "natlm/horizon/frame_from_mat.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/sim/dataset_writer.hpp"
#include "natlm/sim/sim_config.hpp"
#include "natlm/sim/world.hpp"
#include "reference/horizon_matcher.hpp"
#include "scratch.hpp"
#include "synthetic.hpp"

using namespace natlm;

namespace {

struct Frames {
  ring::Ring ring;
  std::vector<HorizonScan> scans;
  std::vector<double> truth_deg;
};

// A small rendered set (lab preset): its ring and every frame's scan.
Frames render(const std::filesystem::path& dir, int frames, std::uint64_t seed) {
  const std::string cfgDir = std::string(NATLM_SOURCE_DIR) + "/config";
  sim::FramesOptions opt;
  opt.seed = seed;
  opt.frames = frames;
  sim::writeFramesDataset(sim::presetWorld("lab", cfgDir),
                          sim::loadSimParams(sim::defaultSimParamsPath(cfgDir)), opt, dir.string());
  const auto ds = dataset::loadDataset(dir.string());
  const horizon::HorizonSampler sampler(horizon::loadSamplerParams(Config::load(cfgDir + "/horizon.yml")));
  std::vector<HorizonScan> calib(ds.ring_frames.size());
  std::vector<ring::CalibrationView> views;
  for (std::size_t i = 0; i < ds.ring_frames.size(); ++i) {
    const auto& rf = ds.ring_frames[i];
    const cv::Mat img = dataset::loadImage(ds, rf.image, rf.line, "ring_frames.csv");
    sampler.sample(horizon::frameFromMat(img, rf.horizon, ds.camera), calib[i]);
    views.push_back({&calib[i], rf.heading_deg});
  }
  Frames f;
  f.ring = ring::buildRing(views, 0.25);
  for (const auto& fr : ds.frames) {
    const cv::Mat img = dataset::loadImage(ds, fr.image, fr.line, "frames.csv");
    f.scans.emplace_back();
    sampler.sample(horizon::frameFromMat(img, fr.horizon, ds.camera), f.scans.back());
    f.truth_deg.push_back(*fr.centre_heading_deg);
  }
  return f;
}

const Frames& frames() {
  static const Frames f = [] {
    const natlm::testsupport::ScratchDir scratch;
    Frames r = render(scratch.path(), 24, 21);
    std::filesystem::remove_all(scratch.path());
    return r;
  }();
  return f;
}

template <class P>
void vary(P& p, int variant) {
  if (variant == 1) {  // float kernel, no contrast term, one rigid template, every offset
    p.fixed_point = false;
    p.contrast_weight = 0.0;
    p.parts = 1;
    p.adaptive_offsets = false;
  } else if (variant == 2) {  // the horizon tracked, the gradient channel on
    p.horizon_track_rate = 0.2;
    p.channel_weight[3] = 0.5;
  }
}

}  // namespace

TEST(HeadingFullSearch, SameLikelihoodsBitForBitAsBeforeTheCoarseSearch) {
  const Frames& f = frames();
  ASSERT_EQ(f.scans.size(), 24u);
  for (int variant = 0; variant < 3; ++variant) {
    heading::HorizonMatcher::Params np;
    np.coarse_peaks = 0;
    heading::reference::HorizonMatcher::Params rp;
    vary(np, variant);
    vary(rp, variant);
    heading::HorizonMatcher now(np);
    heading::reference::HorizonMatcher before(rp);
    now.prepare(f.ring);
    before.prepare(f.ring);
    HeadingLikelihood a, b;
    int informative = 0;
    for (std::size_t i = 0; i < f.scans.size(); ++i) {
      a.p.assign(360, 0.0f);
      b.p.assign(360, 0.0f);
      now.estimate(f.scans[i], a);
      before.estimate(f.scans[i], b);
      ASSERT_EQ(a.p.size(), b.p.size());
      EXPECT_EQ(std::memcmp(a.p.data(), b.p.data(), a.p.size() * sizeof(float)), 0)
          << "variant " << variant << ", frame " << i;
      EXPECT_EQ(a.horizon_offset_deg, b.horizon_offset_deg) << "variant " << variant << ", frame " << i;
      EXPECT_EQ(now.quality().per_term, before.quality().per_term);
      EXPECT_EQ(now.quality().margin, before.quality().margin);
      informative += a.confidence > 0.0f;
    }
    EXPECT_GE(informative, 20) << "variant " << variant;  // (the frames carry information)
  }
}

TEST(HeadingFullSearch, CoarseToFineFindsTheFullSearchsPeaksAndKeepsItsNll) {
  const Frames& f = frames();
  heading::HorizonMatcher::Params full, coarse;
  ASSERT_EQ(full.coarse_peaks, 0);  // (the shipped default: the full search)
  coarse.coarse_peaks = 2;
  heading::HorizonMatcher a(full), b(coarse);
  a.prepare(f.ring);
  b.prepare(f.ring);
  HeadingLikelihood ha, hb;
  int same = 0, differ = 0;
  double nllFull = 0.0, nllCoarse = 0.0;
  std::vector<double> change;  // per frame: the NLL at the truth, coarse to fine less full
  for (std::size_t i = 0; i < f.scans.size(); ++i) {
    ha.p.assign(360, 0.0f);
    hb.p.assign(360, 0.0f);
    a.estimate(f.scans[i], ha);
    b.estimate(f.scans[i], hb);
    same += angularDistance(test::argmax(ha.p), test::argmax(hb.p)) <= 2.0;
    for (std::size_t k = 0; k < 360; ++k) differ += ha.p[k] != hb.p[k];
    const auto t = static_cast<std::size_t>(std::lround(f.truth_deg[i])) % 360;
    const double la = -std::log(std::max(1e-12, static_cast<double>(ha.p[t]))),
                 lb = -std::log(std::max(1e-12, static_cast<double>(hb.p[t])));
    nllFull += la;
    nllCoarse += lb;
    change.push_back(std::fabs(lb - la));
  }
  const double frames = static_cast<double>(f.scans.size());
  EXPECT_GE(same, 22) << "the coarse-to-fine peak is the full search's on " << same << " of " << frames;
  // Measured when written: 2.75 -> 3.05 per degree, the mean moved by one frame whose truth lies where the
  // fine pass did not look (docs/heading.md, "Coarse to fine"); most frames change by hundredths.
  EXPECT_LE(nllCoarse / frames, nllFull / frames + 0.4) << "full " << nllFull / frames;
  std::nth_element(change.begin(), change.begin() + static_cast<std::ptrdiff_t>(change.size() / 2),
                   change.end());
  EXPECT_LE(change[change.size() / 2], 0.15) << "median change of the NLL per frame";  // (0.07 when written)
  EXPECT_GT(differ, 0);  // (it is another search, not the full one again)
}
