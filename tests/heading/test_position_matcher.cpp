// The default estimator with a ring that knows distances: the warp is the identity at the centre, and
// views from off-centre positions of a round room give their centre-heading.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "natlm/heading/position_matcher.hpp"
#include "synthetic.hpp"

using namespace natlm;

namespace {
constexpr double kRadius = 5.0;  // m: the surroundings, a round room

// What a robot at (x, y) sees looking along heading_deg: every column's ray meets the room's wall at
// some point, whose bearing from the centre picks the colour. Returns the true centre-heading.
double viewFrom(const test::SegmentWorld& w, double x, double y, double heading_deg, HorizonScan& s) {
  s = test::scanOf(w, 0.0);
  auto hit = [&](double bearing_deg) {
    const double ux = std::cos(bearing_deg * kRadPerDeg), uy = std::sin(bearing_deg * kRadPerDeg);
    const double pu = x * ux + y * uy;
    const double t = -pu + std::sqrt(pu * pu - (x * x + y * y) + kRadius * kRadius);
    return wrap360(std::atan2(y + t * uy, x + t * ux) * kDegPerRad);
  };
  for (int c = 0; c < s.cols; ++c) {
    const auto k =
        static_cast<std::size_t>(w.at(hit(heading_deg + s.bearing_deg[static_cast<std::size_t>(c)])));
    for (int r = 0; r < s.rows; ++r) {
      const std::size_t i = s.at(r, c);
      s.y[i] = w.y[k];
      s.u[i] = w.u[k];
      s.v[i] = w.v[k];
    }
  }
  return hit(heading_deg);
}

ring::Ring roundRoom(const test::SegmentWorld& w) {
  ring::Ring r = test::ringOf(w);
  r.distance_m.assign(static_cast<std::size_t>(r.bins), static_cast<float>(kRadius));
  return r;
}

heading::PositionMatcher::Params params() {
  heading::PositionMatcher::Params p;
  p.warped.scales = {0.85, 1.0, 1.18};
  return p;
}
}  // namespace

TEST(WarpRing, AtTheCentreItIsTheRing) {
  const auto world = test::SegmentWorld::random(3, 24);
  const auto ring = roundRoom(world);
  std::vector<float> centre;
  const auto w = heading::warpRing(ring, 0.0, 0.0, kRadius, centre);
  ASSERT_EQ(w.bins, ring.bins);
  for (int k = 0; k < ring.bins; k += 7) {
    EXPECT_NEAR(angularDistance(centre[static_cast<std::size_t>(k)], k * ring.resolution_deg), 0.0, 1e-3);
    for (int r = 0; r < ring.rows; r += 11) EXPECT_NEAR(w.y[w.at(r, k)], ring.y[ring.at(r, k)], 1e-3f);
  }
}

TEST(WarpRing, NearerSurroundingsLookWider) {
  // From (3, 0) the wall at bearing 0 is 2 m away instead of 5: the arc around it spreads over a
  // wider angle, the opposite side (8 m away) narrower.
  const auto world = test::SegmentWorld::random(4, 24);
  const auto ring = roundRoom(world);
  std::vector<float> centre;
  heading::warpRing(ring, 3.0, 0.0, kRadius, centre);
  const auto at = [&](double deg) {
    return centre[static_cast<std::size_t>(std::lround(deg / ring.resolution_deg))];
  };
  EXPECT_NEAR(at(0.0), 0.0, 0.3);
  EXPECT_NEAR(at(180.0), 180.0, 0.3);
  EXPECT_LT(wrap180(at(20.0)), 10.0);           // 20 deg seen from (3, 0) is less than 10 deg of the ring
  EXPECT_GT(wrap360(at(160.0)), 160.0 - 60.0);  // the far side: compressed, not reordered
}

TEST(PositionMatcher, OffCentreViewsGiveTheirCentreHeading) {
  const auto world = test::SegmentWorld::random(31, 30);
  heading::PositionMatcher m(params());
  m.prepare(roundRoom(world));
  ASSERT_FALSE(m.positions().empty());
  HorizonScan scan;
  HeadingLikelihood h;
  h.p.assign(360, 0.0f);
  for (const auto& [x, y, heading] :
       {std::array<double, 3>{3.0, 0.0, 90.0}, {-3.0, 1.5, 10.0}, {1.5, -1.5, 250.0}, {2.2, 1.0, 140.0}}) {
    const double truth = viewFrom(world, x, y, heading, scan);
    m.estimate(scan, h);
    EXPECT_LE(angularDistance(test::argmax(h.p), truth), 3.0)
        << "at (" << x << ", " << y << ") heading " << heading;
  }
}

TEST(PositionMatcher, WithoutDistancesItIsThePlainMatcher) {
  const auto world = test::SegmentWorld::random(32, 30);
  auto p = params();
  heading::PositionMatcher m(p);
  heading::HorizonMatcher plain(p.plain);
  const auto ring = test::ringOf(world);  // no distances
  m.prepare(ring);
  plain.prepare(ring);
  EXPECT_TRUE(m.positions().empty());
  const auto scan = test::scanOf(world, 77.0);
  HeadingLikelihood a, b;
  a.p.assign(360, 0.0f);
  b.p.assign(360, 0.0f);
  m.estimate(scan, a);
  plain.estimate(scan, b);
  for (std::size_t k = 0; k < a.p.size(); ++k) ASSERT_FLOAT_EQ(a.p[k], b.p[k]);
}

TEST(PositionMatcher, UniformSurroundingsStayFlat) {
  const auto world = test::SegmentWorld::uniform(120, 128, 128);
  heading::PositionMatcher m(params());
  m.prepare(roundRoom(world));
  HeadingLikelihood h;
  h.p.assign(360, 0.0f);
  m.estimate(test::scanOf(world, 10.0), h);
  for (float x : h.p) ASSERT_NEAR(x, 1.0f / 360.0f, 1e-6f);
}
