#include "natlm/landmarks/triangulation.hpp"

#include <algorithm>
#include <cmath>

#include "natlm/core/angles.hpp"

namespace natlm::landmarks {

TriangulationResult triangulateBearings(double pa_x, double pa_y, double bearing_a_deg, double pb_x, double pb_y,
                                        double bearing_b_deg, const TriangulationParams& params) {
  TriangulationResult r;
  const double ta = bearing_a_deg * kRadPerDeg, tb = bearing_b_deg * kRadPerDeg;
  const double dax = std::cos(ta), day = std::sin(ta), dbx = std::cos(tb), dby = std::sin(tb);
  // pa + ra da = pb + rb db; Cramer's rule with cross = da x db = sin(angle between the rays).
  const double cross = dax * dby - day * dbx;
  r.intersection_angle_deg = std::asin(std::min(1.0, std::fabs(cross))) * kDegPerRad;
  if (r.intersection_angle_deg < params.min_intersection_angle_deg) {
    r.status = TriangulationStatus::kParallel;
    return r;
  }
  const double wx = pb_x - pa_x, wy = pb_y - pa_y;
  const double ra = (wx * dby - wy * dbx) / cross;
  const double rb = (wx * day - wy * dax) / cross;
  r.range_a_m = ra;
  r.range_b_m = rb;
  r.x_m = pa_x + ra * dax;
  r.y_m = pa_y + ra * day;
  if (ra <= 0.0 || rb <= 0.0) { r.status = TriangulationStatus::kBehind; return r; }
  if (ra > params.max_range_m || rb > params.max_range_m) { r.status = TriangulationStatus::kTooFar; return r; }
  // First-order propagation of the two bearing errors (derivation in the header).
  const double s2 = std::pow(params.bearing_sigma_deg * kRadPerDeg, 2);
  const double ka = ra / cross, kb = -rb / cross;
  const double j1x = ka * dbx, j1y = ka * dby, j2x = kb * dax, j2y = kb * day;
  const double p2 = params.pose_sigma_m * params.pose_sigma_m;
  r.cov = {s2 * (j1x * j1x + j2x * j2x) + p2, s2 * (j1x * j1y + j2x * j2y), s2 * (j1y * j1y + j2y * j2y) + p2};
  const double tr = r.cov[0] + r.cov[2], det = r.cov[0] * r.cov[2] - r.cov[1] * r.cov[1];
  const double lmax = 0.5 * tr + std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  r.status = std::sqrt(lmax) > params.max_sigma_m ? TriangulationStatus::kTooUncertain : TriangulationStatus::kOk;
  return r;
}

namespace {

void push(const TriangulationResult& t, FeatureKind kind, const ColourBand& ba, const ColourBand* beyond, int ia,
          int ib, std::vector<Landmark>& out) {
  Landmark l;
  l.x_m = t.x_m;
  l.y_m = t.y_m;
  l.cov = t.cov;
  l.kind = kind;
  l.y = ba.y; l.u = ba.u; l.v = ba.v;
  const ColourBand& o = beyond ? *beyond : ba;
  l.y2 = o.y; l.u2 = o.u; l.v2 = o.v;
  l.range_a_m = t.range_a_m;
  l.range_b_m = t.range_b_m;
  l.intersection_angle_deg = t.intersection_angle_deg;
  l.band_a = ia;
  l.band_b = ib;
  out.push_back(l);
}

}  // namespace

int triangulatePairs(const Pose2& pose_a, const std::vector<ColourBand>& bands_a, const Pose2& pose_b,
                     const std::vector<ColourBand>& bands_b, const std::vector<BandPair>& pairs,
                     const TriangulationParams& params, bool edges, std::vector<Landmark>& out) {
  int added = 0;
  auto tri = [&](double rel_a, double rel_b) {
    return triangulateBearings(pose_a.x_m, pose_a.y_m, pose_a.heading_deg + rel_a, pose_b.x_m, pose_b.y_m,
                               pose_b.heading_deg + rel_b, params);
  };
  auto adjacent = [](const std::vector<ColourBand>& bands, int left, int right) {
    return bands[static_cast<std::size_t>(left)].last_col + 1 == bands[static_cast<std::size_t>(right)].first_col;
  };
  for (std::size_t idx = 0; idx < pairs.size(); ++idx) {
    const BandPair& p = pairs[idx];
    const ColourBand& a = bands_a[static_cast<std::size_t>(p.a)];
    const ColourBand& b = bands_b[static_cast<std::size_t>(p.b)];
    // The band's neighbour beyond an edge, when it is the adjacent band in the sequence.
    auto neighbour = [&](int i, int step) -> const ColourBand* {
      const int n = i + step;
      if (n < 0 || n >= static_cast<int>(bands_a.size())) return nullptr;
      return (step < 0 ? adjacent(bands_a, n, i) : adjacent(bands_a, i, n)) ? &bands_a[static_cast<std::size_t>(n)] : nullptr;
    };
    // An edge is the same physical colour change in both views when the bands on its far side
    // are matched to each other as well (pairs are ordered, so that is the neighbouring pair).
    bool left_ok = !a.open_left && !b.open_left;
    bool right_ok = !a.open_right && !b.open_right;
    if (edges && params.consistent_edges) {
      left_ok = left_ok && idx > 0 && pairs[idx - 1] == BandPair{p.a - 1, p.b - 1} && adjacent(bands_a, p.a - 1, p.a) &&
                adjacent(bands_b, p.b - 1, p.b);
      right_ok = right_ok && idx + 1 < pairs.size() && pairs[idx + 1] == BandPair{p.a + 1, p.b + 1} &&
                 adjacent(bands_a, p.a, p.a + 1) && adjacent(bands_b, p.b, p.b + 1);
    }
    // The report's landmark: the centre of the band in both views. A band cut by the image border
    // has no meaningful centre, so it is skipped.
    const bool centre_ok = edges ? (left_ok && right_ok) : (!a.open_left && !a.open_right && !b.open_left && !b.open_right);
    if (centre_ok) {
      const auto t = tri(a.centreDeg(), b.centreDeg());
      if (t.status == TriangulationStatus::kOk) { push(t, FeatureKind::kCentre, a, nullptr, p.a, p.b, out); ++added; }
    }
    if (!edges) continue;
    if (left_ok) {
      const auto t = tri(a.bearing_left_deg, b.bearing_left_deg);
      if (t.status == TriangulationStatus::kOk) {
        push(t, FeatureKind::kLeftEdge, a, neighbour(p.a, -1), p.a, p.b, out);
        ++added;
      }
    }
    if (right_ok) {
      const auto t = tri(a.bearing_right_deg, b.bearing_right_deg);
      if (t.status == TriangulationStatus::kOk) {
        push(t, FeatureKind::kRightEdge, a, neighbour(p.a, +1), p.a, p.b, out);
        ++added;
      }
    }
  }
  return added;
}

PairGate triangulationGate(const Pose2& pose_a, const std::vector<ColourBand>& bands_a, const Pose2& pose_b,
                           const std::vector<ColourBand>& bands_b, const TriangulationParams& params) {
  return [&pose_a, &bands_a, &pose_b, &bands_b, params](int i, int j) {
    const ColourBand& a = bands_a[static_cast<std::size_t>(i)];
    const ColourBand& b = bands_b[static_cast<std::size_t>(j)];
    // The most trustworthy bearing the two views share: the centre when both bands are whole,
    // else a boundary that is a real edge in both; two bands cut on both sides cannot be tested.
    double ra = 0.0, rb = 0.0;
    if (!a.open_left && !a.open_right && !b.open_left && !b.open_right) {
      ra = a.centreDeg(); rb = b.centreDeg();
    } else if (!a.open_left && !b.open_left) {
      ra = a.bearing_left_deg; rb = b.bearing_left_deg;
    } else if (!a.open_right && !b.open_right) {
      ra = a.bearing_right_deg; rb = b.bearing_right_deg;
    } else {
      return true;
    }
    const auto t = triangulateBearings(pose_a.x_m, pose_a.y_m, pose_a.heading_deg + ra, pose_b.x_m, pose_b.y_m,
                                       pose_b.heading_deg + rb, params);
    return t.status == TriangulationStatus::kOk || t.status == TriangulationStatus::kTooUncertain;
  };
}

}  // namespace natlm::landmarks
