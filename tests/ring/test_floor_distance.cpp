// floorDistances: ground-contact distances on synthetic calibration frames drawn by hand: a level
// camera 0.5 m above the floor, a frontal wall at depth 5 m, carpet (with a field line) up to
// depth 4 m and a different floor between the carpet and the wall. Every column's expected
// distance is Zw / cos(bearing off the optical axis).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "natlm/core/angles.hpp"
#include "natlm/ring/floor_distance.hpp"

namespace natlm::ring {
namespace {

constexpr int kW = 320, kH = 240;

CameraIntrinsics camera() {
  CameraIntrinsics c;
  c.width = kW;
  c.height = kH;
  c.fx = c.fy = 300.0;
  c.cx = 159.5;
  c.cy = 119.5;
  c.height_m = 0.5;
  return c;
}

struct Bgr {
  std::uint8_t b, g, r;
};

/// Rows below the horizon see the ground at depth Z = fy h / (v - cy); the wall hides everything
/// at depth >= wall_m. `carpet_m` < `wall_m` leaves a band of room floor.
std::vector<std::uint8_t> drawScene(double carpet_m, double wall_m, bool field_line) {
  const CameraIntrinsics c = camera();
  std::vector<std::uint8_t> px(static_cast<std::size_t>(kW * kH * 3));
  const Bgr carpet{40, 150, 40}, line{235, 235, 235}, room{150, 110, 190}, wall{170, 170, 170};
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) {
      Bgr col = wall;
      if (v > c.cy) {
        const double z = c.fy * c.height_m / (v - c.cy);
        if (z < carpet_m)
          col = field_line && z > 2.0 && z < 2.06 ? line : carpet;
        else if (z < wall_m)
          col = room;
      }
      std::uint8_t* p = &px[static_cast<std::size_t>((v * kW + u) * 3)];
      p[0] = col.b;
      p[1] = col.g;
      p[2] = col.r;
    }
  return px;
}

FloorView view(const std::vector<std::uint8_t>& px, double heading_deg) {
  const CameraIntrinsics c = camera();
  return {{px.data(), kW, kH, static_cast<std::size_t>(kW * 3), PixelFormat::kBgr8},
          {0.0, c.cy, kW - 1.0, c.cy},
          heading_deg,
          0.0,
          0.0};
}

/// Median relative error of the known bins within +-25 deg of the optical axis `heading_deg`, and
/// the share of those bins that are known.
void check(const std::vector<float>& d, double res, double heading_deg, double wall_m, double tol) {
  std::vector<double> rel;
  int bins_in_view = 0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    const double off = wrap180(static_cast<double>(k) * res - heading_deg);
    if (std::fabs(off) > 25.0) continue;
    ++bins_in_view;
    if (!(d[k] > 0.0f)) continue;
    const double truth = wall_m / std::cos(off * kRadPerDeg);
    rel.push_back(std::fabs(static_cast<double>(d[k]) - truth) / truth);
  }
  ASSERT_GT(bins_in_view, 0);
  EXPECT_GE(static_cast<double>(rel.size()), 0.9 * bins_in_view) << "bins with a distance";
  std::sort(rel.begin(), rel.end());
  EXPECT_LT(rel[rel.size() / 2], tol);
  EXPECT_LT(rel.back(), 4.0 * tol) << "worst bin";
}

TEST(FloorDistance, AWallBeyondABandOfFloorIsFoundAtItsBase) {
  const auto px = drawScene(4.0, 5.0, true);
  FloorReport rep;
  const auto d = floorDistances({view(px, 90.0)}, camera(), 0.25, FloorParams{}, &rep);
  ASSERT_EQ(d.size(), 1440u);
  check(d, 0.25, 90.0, 5.0, 0.02);
  // The floor beyond the carpet was found (the room colour, not the wall's).
  EXPECT_GT(rep.floor_v, 150.0);
  // Nothing behind the camera.
  EXPECT_EQ(d[static_cast<std::size_t>(270.0 / 0.25)], 0.0f);
}

TEST(FloorDistance, AWallStandingOnTheCarpetIsNotClimbed) {
  // No room floor: the colour above the carpet's edge is the wall's; following it would reach the
  // horizon, so the carpet's edge is the contact.
  const auto px = drawScene(5.0, 5.0, false);
  const auto d = floorDistances({view(px, 0.0)}, camera(), 0.5, FloorParams{}, nullptr);
  check(d, 0.5, 0.0, 5.0, 0.02);
}

TEST(FloorDistance, ContactsInsideTheFieldLinesAreNotSurroundings) {
  // A wall 2.5 m ahead along +y: with a 6 m wide field (lines at y = +-3 m) it stands on the field,
  // so it is something on the field (a robot, a marking), not part of the surroundings.
  const auto px = drawScene(2.5, 2.5, false);
  FloorParams p;
  FloorReport rep;
  const auto open = floorDistances({view(px, 90.0)}, camera(), 0.5, p, &rep);
  check(open, 0.5, 90.0, 2.5, 0.02);
  EXPECT_EQ(rep.inside_field, 0);
  p.field_half_length_m = 4.5;
  p.field_half_width_m = 3.0;
  const auto fenced = floorDistances({view(px, 90.0)}, camera(), 0.5, p, &rep);
  EXPECT_EQ(fenced[static_cast<std::size_t>(90.0 / 0.5)], 0.0f);
  EXPECT_GT(rep.inside_field, 100);
}

TEST(FloorDistance, ViewsAtDifferentHeadingsFillTheirOwnBins) {
  const auto a = drawScene(4.0, 6.0, false), b = drawScene(4.0, 6.0, false);
  const auto d = floorDistances({view(a, 30.0), view(b, 200.0)}, camera(), 0.25, FloorParams{}, nullptr);
  check(d, 0.25, 30.0, 6.0, 0.03);
  check(d, 0.25, 200.0, 6.0, 0.03);
}

TEST(FloorDistance, BadInputIsRefused) {
  const auto px = drawScene(4.0, 5.0, false);
  FloorView v = view(px, 0.0);
  v.image.format = PixelFormat::kYuyv;
  EXPECT_THROW((void)floorDistances({v}, camera(), 0.25, FloorParams{}), std::invalid_argument);
  CameraIntrinsics c = camera();
  c.height_m = 0.0;
  EXPECT_THROW((void)floorDistances({view(px, 0.0)}, c, 0.25, FloorParams{}), std::invalid_argument);
  FloorView flat = view(px, 0.0);
  flat.horizon = {10.0, 100.0, 10.0, 140.0};  // vertical: not a horizon
  EXPECT_THROW((void)floorDistances({flat}, camera(), 0.25, FloorParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace natlm::ring
