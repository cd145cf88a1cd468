// The report's two methods on synthetic rings whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "natlm/heading/baselines.hpp"
#include "natlm/heading/estimator.hpp"
#include "refusals.hpp"
#include "synthetic.hpp"

using namespace natlm;

namespace {

double runArgmaxDeg(heading::Estimator& e, const ring::Ring& ring, const HorizonScan& scan) {
  e.prepare(ring);
  HeadingLikelihood h;
  h.p.assign(360, 0.0f);
  h.horizon_offset_deg = 9.0f;  // (left by another method that used the same likelihood)
  e.estimate(scan, h);
  const double sum = std::accumulate(h.p.begin(), h.p.end(), 0.0);
  EXPECT_NEAR(sum, 1.0, 1e-4);
  for (float x : h.p) EXPECT_GE(x, 0.0f);
  EXPECT_EQ(h.horizon_offset_deg, 0.0f);  // (the report's methods do not look for the horizon)
  return test::argmax(h.p) * h.binWidthDeg();
}

}  // namespace

TEST(CrossCorrelation, FindsTheHeadingOfASyntheticView) {
  const auto world = test::SegmentWorld::random(3, 24);
  const auto ring = test::ringOf(world);
  heading::CrossCorrelation xc({});
  for (double h : {12.0, 100.0, 359.0, 0.5, 181.0}) {
    const double est = runArgmaxDeg(xc, ring, test::scanOf(world, h));
    EXPECT_LE(angularDistance(est, h), 1.0) << "true heading " << h;
  }
}

TEST(CrossCorrelation, WrapsAroundTheSeam) {
  // A view centred on 0 deg straddles the ring's seam: displacements near N must wrap.
  const auto world = test::SegmentWorld::random(5, 30);
  const auto ring = test::ringOf(world);
  heading::CrossCorrelation xc({});
  EXPECT_LE(angularDistance(runArgmaxDeg(xc, ring, test::scanOf(world, 2.0)), 2.0), 1.0);
  EXPECT_LE(angularDistance(runArgmaxDeg(xc, ring, test::scanOf(world, 358.0)), 358.0), 1.0);
}

TEST(CrossCorrelation, UniformRingGivesAFlatDistribution) {
  const auto world = test::SegmentWorld::uniform(120, 128, 128);
  const auto ring = test::ringOf(world);
  heading::CrossCorrelation xc({});
  xc.prepare(ring);
  HeadingLikelihood h;
  h.p.assign(360, 0.0f);
  xc.estimate(test::scanOf(world, 40.0), h);
  for (float x : h.p) EXPECT_NEAR(x, 1.0f / 360.0f, 1e-6f);
  EXPECT_LT(h.confidence, 1e-3f);
}

TEST(RegionBinning, VotesForTheRegionWhoseColoursAreSeen) {
  // Two colours only: one 40-degree arc is red-ish, the rest grey; a view into the red arc must make
  // the regions inside it win.
  test::SegmentWorld w;
  w.start_deg = {0.0, 100.0, 140.0};
  w.y = {100, 80, 100};
  w.u = {128, 90, 128};
  w.v = {128, 200, 128};
  const auto ring = test::ringOf(w);
  heading::RegionBinning rb({36, 30.0f, 360});
  rb.prepare(ring);
  HeadingLikelihood h;
  h.p.assign(360, 0.0f);
  rb.estimate(test::scanOf(w, 120.0), h);
  const double est = test::argmax(h.p);
  EXPECT_GE(est, 100.0);
  EXPECT_LE(est, 140.0);
  EXPECT_NEAR(std::accumulate(h.p.begin(), h.p.end(), 0.0), 1.0, 1e-4);
}

TEST(Factory, KnowsTheMethodsAndRejectsOthers) {
  for (const auto& m : heading::methodNames()) EXPECT_EQ(heading::makeEstimator(m)->name(), m);
  EXPECT_THROW(heading::makeEstimator("nonsense"), std::invalid_argument);
}

TEST(EveryMethod, RefusesAnUnusableRingAndNamesTheField) {
  // A ring assembled by a firmware's own code (not loadRing): every method's prepare() says what is
  // wrong instead of reading past a short array or matching NaN.
  const auto good = test::ringOf(test::SegmentWorld::random(3, 24));
  struct Case {
    const char* field;
    void (*spoil)(ring::Ring&);
  };
  const Case cases[] = {
      {"y", [](ring::Ring& r) { r.y.pop_back(); }},
      {"v", [](ring::Ring& r) { r.v[7] = std::nanf(""); }},
      {"weight", [](ring::Ring& r) { r.weight[3] = -1.0f; }},
      {"resolution_deg", [](ring::Ring& r) { r.resolution_deg *= 2.0; }},
      {"distance_m", [](ring::Ring& r) { r.distance_m.assign(5, 3.0f); }},
  };
  for (const auto& name : heading::methodNames()) {
    auto est = heading::makeEstimator(name);
    EXPECT_NO_THROW(est->prepare(good)) << name;
    for (const auto& c : cases) {
      auto bad = good;
      c.spoil(bad);
      try {
        est->prepare(bad);
        ADD_FAILURE() << name << " accepted a bad " << c.field;
      } catch (const std::invalid_argument& e) {
        natlm::testsupport::noteRefusal(e.what());
        const std::string what = e.what();
        EXPECT_NE(what.find(std::string("the ring's ") + c.field), std::string::npos) << what;
        EXPECT_NE(what.find(name), std::string::npos) << what;
      }
    }
  }
}

TEST(EveryMethod, AScanWithoutSamplesIsFlatAndAMalformedOneIsRefused) {
  const auto world = test::SegmentWorld::random(3, 24);
  const auto plainRing = test::ringOf(world);
  auto distanceRing = plainRing;  // "default" then matches a grid of positions
  distanceRing.distance_m.assign(static_cast<std::size_t>(distanceRing.bins), 6.0f);
  auto names = heading::methodNames();
  names.emplace_back("default with distances");
  for (const auto& name : names) {
    const bool distances = name == "default with distances";
    auto est = heading::makeEstimator(distances ? "default" : name);
    est->prepare(distances ? distanceRing : plainRing);
    HeadingLikelihood h;
    h.p.assign(360, 0.0f);
    HorizonScan empty = test::scanOf(world, 40.0);
    empty.resize(empty.rows, 0);  // the horizon outside the image: no columns
    est->estimate(empty, h);
    for (float x : h.p) ASSERT_NEAR(x, 1.0f / 360.0f, 1e-6f) << name;
    EXPECT_EQ(h.confidence, 0.0f) << name;
    for (const char* field : {"y", "valid", "bearing_deg", "row_offset_px", "u", "v", "bearing_deg "}) {
      HorizonScan bad = test::scanOf(world, 40.0);
      std::string f = field;
      if (f == "y") bad.y.pop_back();
      if (f == "valid") bad.valid.clear();
      if (f == "bearing_deg") bad.bearing_deg.push_back(0.0f);
      if (f == "row_offset_px") bad.row_offset_px.pop_back();
      if (f == "u") bad.u[bad.u.size() / 2] = std::nanf("");  // non-finite values
      if (f == "v") bad.v.back() = std::numeric_limits<float>::infinity();
      if (f == "bearing_deg ") {
        bad.bearing_deg.front() = std::nanf("");
        f = "bearing_deg";
      }
      try {
        est->estimate(bad, h);
        ADD_FAILURE() << name << " estimated from a scan with a bad " << f;
      } catch (const std::invalid_argument& e) {
        natlm::testsupport::noteRefusal(e.what());
        EXPECT_NE(std::string(e.what()).find(std::string("the scan's ") + f), std::string::npos) << e.what();
      }
    }
    // A scan marked finite (the horizon sampler's) is not searched for NaN: the flag is the promise.
    HorizonScan marked = test::scanOf(world, 40.0);
    marked.finite = true;
    EXPECT_NO_THROW(est->estimate(marked, h)) << name;
    // and a usable scan afterwards still gives an answer
    est->estimate(test::scanOf(world, 40.0), h);
    EXPECT_GT(h.confidence, 0.0f) << name;
  }
}
