// The default estimator's full search gives the same likelihoods, bit for bit, as the estimator did
// when data/full_search_golden.txt was written (before the per-ring tables and the coarse-to-fine
// search): per frame of the project's own simulator and per configuration, a 64-bit FNV-1a hash of
// the likelihood, the horizon offset found and the match's quality. The portable kernels are used,
// so the hashes do not depend on the machine's vector instructions (the vector kernels equal the
// portable ones: test_correlation_kernel, test_band_row_sums).
// NATLM_UPDATE_GOLDEN=1 rewrites the file from the code as it is (only when a change of the
// likelihoods is intended; say so in the commit).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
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
#include "scratch.hpp"
#include "synthetic.hpp"

using namespace natlm;

namespace {

const std::string kGolden = std::string(NATLM_SOURCE_DIR) + "/tests/heading/data/full_search_golden.txt";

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

// Configurations: 0 the shipped default, 1 float kernel without the contrast term, one rigid
// template and every offset, 2 the horizon tracked and the gradient channel on.
void vary(heading::HorizonMatcher::Params& p, int variant) {
  p.kernel_isa = "portable";
  if (variant == 1) {
    p.fixed_point = false;
    p.contrast_weight = 0.0;
    p.parts = 1;
    p.adaptive_offsets = false;
  } else if (variant == 2) {
    p.horizon_track_rate = 0.2;
    p.channel_weight[3] = 0.5;
  }
}

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  template <class T>
  void add(const T& x) {
    add(&x, sizeof x);
  }
};

// One line per variant and frame: "variant frame hash" (the full search: coarse_peaks 0).
std::vector<std::string> hashes(const Frames& f) {
  std::vector<std::string> lines;
  for (int variant = 0; variant < 3; ++variant) {
    heading::HorizonMatcher::Params p;
    p.coarse_peaks = 0;
    vary(p, variant);
    heading::HorizonMatcher m(p);
    m.prepare(f.ring);
    HeadingLikelihood h;
    for (std::size_t i = 0; i < f.scans.size(); ++i) {
      h.p.assign(360, 0.0f);
      m.estimate(f.scans[i], h);
      Fnv fnv;
      fnv.add(h.p.data(), h.p.size() * sizeof(float));
      fnv.add(h.horizon_offset_deg);
      fnv.add(m.quality().per_term);
      fnv.add(m.quality().margin);
      std::ostringstream l;
      l << variant << " " << i << " " << std::hex << fnv.h;
      lines.push_back(l.str());
    }
  }
  return lines;
}

}  // namespace

const Frames& frames() {
  static const Frames f = [] {
    const natlm::testsupport::ScratchDir scratch;
    return render(scratch.path(), 24, 21);
  }();
  return f;
}

TEST(HeadingFullSearch, SameLikelihoodsBitForBitAsTheGoldenFile) {
#ifndef __OPTIMIZE__
  // (the hashes are of an optimised build; an unoptimised one, the asan preset's Debug, differs in
  // the last bits of some likelihoods, and not from memory left uninitialised: valgrind's memcheck
  // finds no such read on this test. Under valgrind the hashes differ too, as OpenCV's rendering
  // takes its AVX2 paths there instead of AVX-512.)
  GTEST_SKIP() << "the golden hashes are of an optimised build";
#endif
  const Frames& f = frames();
  ASSERT_EQ(f.scans.size(), 24u);
  const std::vector<std::string> now = hashes(f);
  if (const char* u = std::getenv("NATLM_UPDATE_GOLDEN"); u != nullptr && std::string(u) == "1") {
    const std::string tmp = kGolden + ".tmp";
    {
      std::ofstream out(tmp);
      out << "# variant frame fnv1a64 (tests/heading/test_full_search.cpp; NATLM_UPDATE_GOLDEN=1 rewrites "
             "it)\n";
      for (const auto& l : now) out << l << "\n";
      ASSERT_TRUE(out.good()) << tmp;
    }
    std::filesystem::rename(tmp, kGolden);
  }
  std::ifstream in(kGolden);
  ASSERT_TRUE(in.good()) << kGolden;
  std::vector<std::string> golden;
  for (std::string l; std::getline(in, l);)
    if (!l.empty() && l[0] != '#') golden.push_back(l);
  ASSERT_EQ(golden.size(), now.size()) << kGolden;
  for (std::size_t i = 0; i < now.size(); ++i) EXPECT_EQ(now[i], golden[i]) << "(variant frame hash)";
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
  const double n = static_cast<double>(f.scans.size());
  EXPECT_GE(same, 22) << "the coarse-to-fine peak is the full search's on " << same << " of " << n;
  // Measured when written: 2.75 -> 3.05 per degree, the mean moved by one frame whose truth lies where
  // the fine pass did not look (docs/heading.md, "Cost"); most frames change by hundredths.
  EXPECT_LE(nllCoarse / n, nllFull / n + 0.4) << "full " << nllFull / n;
  std::nth_element(change.begin(), change.begin() + static_cast<std::ptrdiff_t>(change.size() / 2),
                   change.end());
  EXPECT_LE(change[change.size() / 2], 0.15) << "median change of the NLL per frame";  // (0.07 when written)
  EXPECT_GT(differ, 0);  // (it is another search, not the full one again)
}
