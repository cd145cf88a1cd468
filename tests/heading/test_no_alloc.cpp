// The per-frame path allocates nothing: global operator new is counted around horizon sampling (with
// the detector's boxes) and every heading method's estimate() after the first frame (which sizes the
// buffers).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "natlm/heading/estimator.hpp"
#include "natlm/heading/horizon_matcher.hpp"
#include "natlm/horizon/frame_from_mat.hpp"
#include "natlm/horizon/horizon_sampler.hpp"
#include "synthetic.hpp"

#include "counting_new.hpp"

using namespace natlm;

TEST(NoAllocation, SamplingAndEveryMethodAfterTheFirstFrame) {
  const auto world = test::SegmentWorld::random(5, 30);
  const auto ring = test::ringOf(world);
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(90, 120, 150));
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(255));
  img.rowRange(150, 240).setTo(cv::Scalar(40, 140, 40));             // field, with a box standing on it: the
  img(cv::Rect(100, 60, 40, 160)).setTo(cv::Scalar(230, 230, 230));  // occluder mask has work to do
  const CameraIntrinsics cam{320, 240, 299.0, 299.0, 159.5, 119.5, 0.5};
  horizon::SamplerParams sp{45, 2.0, 1.0, 1024, {}};
  sp.occluders.enabled = true;
  horizon::HorizonSampler sampler(sp);
  HorizonScan frameScan;
  const auto scan = test::scanOf(world, 77.0);
  // The frames carry the detector's boxes (CameraFrame::occluders): masking them allocates nothing.
  auto boxed = [&](int i) {
    CameraFrame f = horizon::frameFromMat(img, {0, 110.0 + i, 319, 118.0 - i}, cam);
    f.n_occluders = 2;
    f.occluders[0] = {20.0f, 40.0f, 60.0f + static_cast<float>(i), 230.0f};
    f.occluders[1] = {250.0f, 0.0f, 300.0f, 239.0f};
    return f;
  };
  auto names = heading::methodNames();
  names.emplace_back("circle warp");
  names.emplace_back("ring with distances");
  names.emplace_back("adaptive offsets");
  names.emplace_back("coarse to fine");
  auto withDistances = ring;
  withDistances.distance_m.assign(static_cast<std::size_t>(ring.bins), 5.0f);
  for (const auto& method : names) {
    heading::HorizonMatcher::Params circle;
    circle.obliques_deg = {-30.0, 0.0, 30.0};
    std::unique_ptr<heading::Estimator> est;
    heading::HorizonMatcher::Params adaptive;
    adaptive.offsets_px = {-10.0, -5.0, 0.0, 5.0, 10.0};
    adaptive.adaptive_offsets = true;
    heading::HorizonMatcher::Params coarse;
    coarse.coarse_peaks = 2;
    if (method == "coarse to fine")
      est = std::make_unique<heading::HorizonMatcher>(coarse);
    else if (method == "circle warp")
      est = std::make_unique<heading::HorizonMatcher>(circle);
    else if (method == "adaptive offsets")
      est = std::make_unique<heading::HorizonMatcher>(adaptive);
    else if (method == "ring with distances")
      est = heading::makeEstimator("default");  // warps: the ring knows distances
    else
      est = heading::makeEstimator(method);
    est->prepare(method == "ring with distances" ? withDistances : ring);
    HeadingLikelihood h;
    h.p.assign(360, 0.0f);
    est->estimate(scan, h);  // first frame: buffers take their size
    sampler.sample(boxed(0), frameScan);
    const long before = natlm::testsupport::allocations();
    ASSERT_GT(before, 0) << "the counting operator new is not in use";
    for (int i = 0; i < 5; ++i) {
      sampler.sample(boxed(i), frameScan);
      est->estimate(scan, h);
    }
    // A head looking down at the ball: no horizon in view, every frame; trySample says so unallocated.
    const CameraFrame down = horizon::frameFromMat(img, {0, -400.0, 319, -400.0}, cam);
    for (int i = 0; i < 5; ++i) EXPECT_NE(sampler.trySample(down, frameScan), nullptr);
    EXPECT_EQ(natlm::testsupport::allocations() - before, 0) << method << " allocated on the per-frame path";
    sampler.sample(boxed(4), frameScan);  // (the masks' counts below are of a frame with a horizon)
    EXPECT_GT(sampler.maskedColumns(), 0);
    EXPECT_GT(sampler.boxedSamples(), 0);
  }
}
