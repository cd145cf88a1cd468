#include "natlm/landmarks/relocalisation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "natlm/core/angles.hpp"
#include "reloc_detail.hpp"

namespace natlm::landmarks {
using detail::bearingDeg;
using detail::insideField;
namespace {

RelocResult finish(const std::vector<Observation>& obs, const std::vector<Landmark>& map, const RelocParams& p,
                   const std::vector<std::vector<detail::Association>>& assoc, bool heading_prior,
                   const std::vector<PoseCandidate>& raw) {
  RelocResult r = clusterCandidates(raw, p);
  if (p.refine_iterations > 0) detail::verifyClusters(obs, map, assoc, p, heading_prior, r);
  return r;
}

}  // namespace

void refineClusters(const std::vector<Observation>& obs, const std::vector<Landmark>& map, const RelocParams& params,
                    RelocResult& result, bool heading_prior) {
  detail::verifyClusters(obs, map, detail::associate(obs, map, params), params, heading_prior, result);
}

std::vector<std::vector<detail::Association>> detail::associate(const std::vector<Observation>& obs,
                                                                const std::vector<Landmark>& map,
                                                                const RelocParams& params) {
  const double thr = params.colour_threshold;
  auto dist = [](float y0, float u0, float v0, float y1, float u1, float v1) {
    return static_cast<double>(std::fabs(y0 - y1) + std::fabs(u0 - u1) + std::fabs(v0 - v1));
  };
  std::vector<std::vector<Association>> a(obs.size());
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const Observation& o = obs[i];
    for (std::size_t k = 0; k < map.size(); ++k) {
      const Landmark& l = map[k];
      if (o.kind != l.kind) continue;
      const double kind_w = o.kind == FeatureKind::kCentre ? params.centre_weight : 1.0;
      if (kind_w <= 0.0) continue;
      double d = dist(o.y, o.u, o.v, l.y, l.u, l.v);
      // For an edge the colour beyond it must agree too (both sides of the transition identify it).
      if (o.kind != FeatureKind::kCentre) d = std::max(d, dist(o.y2, o.u2, o.v2, l.y2, l.u2, l.v2));
      if (d <= thr) a[i].push_back({static_cast<int>(k), kind_w * (1.0 - 0.5 * d / thr)});
    }
  }
  return a;
}

void observationsFromBands(const std::vector<ColourBand>& bands, bool edges, std::vector<Observation>& out) {
  out.clear();
  for (std::size_t i = 0; i < bands.size(); ++i) {
    const ColourBand& b = bands[i];
    Observation o;
    o.y = o.y2 = b.y; o.u = o.u2 = b.u; o.v = o.v2 = b.v;
    if (!b.open_left && !b.open_right) {
      o.kind = FeatureKind::kCentre;
      o.bearing_deg = b.centreDeg();
      out.push_back(o);
    }
    if (!edges) continue;
    if (!b.open_left) {
      Observation e = o;
      e.kind = FeatureKind::kLeftEdge;
      e.bearing_deg = b.bearing_left_deg;
      if (i > 0 && bands[i - 1].last_col + 1 == b.first_col) { e.y2 = bands[i - 1].y; e.u2 = bands[i - 1].u; e.v2 = bands[i - 1].v; }
      out.push_back(e);
    }
    if (!b.open_right) {
      Observation e = o;
      e.kind = FeatureKind::kRightEdge;
      e.bearing_deg = b.bearing_right_deg;
      if (i + 1 < bands.size() && bands[i + 1].first_col == b.last_col + 1) {
        e.y2 = bands[i + 1].y; e.u2 = bands[i + 1].u; e.v2 = bands[i + 1].v;
      }
      out.push_back(e);
    }
  }
}

RelocResult relocaliseWithHeading(const std::vector<Observation>& obs, const std::vector<Landmark>& map,
                                  const std::vector<HeadingHypothesis>& headings, const RelocParams& params) {
  const auto assoc = detail::associate(obs, map, params);
  std::vector<PoseCandidate> raw;
  const double min_sin = std::sin(params.min_angle_deg * kRadPerDeg);
  // A heading error displaces the candidates of each pair differently (by range x error), which
  // spreads the true cluster; rays are therefore also cast at headings spread over the
  // hypothesis' error (heading_samples, heading_sigma_deg apart). Candidates keep the hypothesis'
  // heading: it is the prior centre of the verification, which fits the heading itself.
  const int ns = std::max(1, params.heading_samples);
  for (std::size_t q = 0; q < headings.size() * static_cast<std::size_t>(ns); ++q) {
    const HeadingHypothesis& h = headings[q / static_cast<std::size_t>(ns)];
    const int sample = static_cast<int>(q % static_cast<std::size_t>(ns));
    const double cast_deg = h.heading_deg + (sample - (ns - 1) / 2.0) * params.heading_sigma_deg;
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const double ti = (cast_deg + obs[i].bearing_deg) * kRadPerDeg;
      const double dix = std::cos(ti), diy = std::sin(ti);
      for (std::size_t j = i + 1; j < obs.size(); ++j) {
        const double tj = (cast_deg + obs[j].bearing_deg) * kRadPerDeg;
        const double djx = std::cos(tj), djy = std::sin(tj);
        const double cross = dix * djy - diy * djx;
        if (std::fabs(cross) < min_sin) continue;
        for (const detail::Association& ak : assoc[i]) {
          for (const detail::Association& al : assoc[j]) {
            const int k = ak.landmark, l = al.landmark;
            if (k == l) continue;
            // P + ti di = Lk, P + tj dj = Ll  =>  ti di - tj dj = Lk - Ll (Cramer's rule).
            const Landmark& lk = map[static_cast<std::size_t>(k)];
            const Landmark& ll = map[static_cast<std::size_t>(l)];
            const double wx = lk.x_m - ll.x_m, wy = lk.y_m - ll.y_m;
            const double si = (wx * djy - wy * djx) / cross;
            const double sj = (wx * diy - wy * dix) / cross;
            if (si <= 0.0 || sj <= 0.0) continue;  // both landmarks must be in front
            const double px = lk.x_m - si * dix, py = lk.y_m - si * diy;
            if (!insideField(px, py, params)) continue;
            raw.push_back({px, py, wrap360(h.heading_deg), h.weight * ak.weight * al.weight, 1, 0, 0.0});
            if (static_cast<int>(raw.size()) >= params.max_candidates) return finish(obs, map, params, assoc, true, raw);
          }
        }
      }
    }
  }
  return finish(obs, map, params, assoc, true, raw);
}

RelocResult relocaliseWithoutHeading(const std::vector<Observation>& obs, const std::vector<Landmark>& map,
                                     const RelocParams& params) {
  const auto assoc = detail::associate(obs, map, params);
  std::vector<PoseCandidate> raw;
  const std::size_t n = obs.size();
  // Centre of the circle of points from which the chord A->B subtends the signed angle g (inscribed
  // angle theorem: the centre sits on the chord's bisector at (c/2) cot g); `sign` picks the side.
  auto centre = [](const Landmark& a, const Landmark& b, double g_deg, double sign, double& ox, double& oy) {
    const double mx = 0.5 * (a.x_m + b.x_m), my = 0.5 * (a.y_m + b.y_m);
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, c = std::hypot(dx, dy);
    if (c < 1e-6) return false;
    const double h = 0.5 * c / std::tan(std::fabs(g_deg) * kRadPerDeg);
    ox = mx + sign * h * (-dy / c);
    oy = my + sign * h * (dx / c);
    return true;
  };
  auto angleOk = [&](double g) { return std::fabs(g) >= params.min_angle_deg && std::fabs(g) <= 180.0 - params.min_angle_deg; };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double gij = wrap180(obs[j].bearing_deg - obs[i].bearing_deg);
      if (!angleOk(gij)) continue;
      for (std::size_t m = j + 1; m < n; ++m) {
        if (m == i) continue;
        const double gim = wrap180(obs[m].bearing_deg - obs[i].bearing_deg);
        if (!angleOk(gim)) continue;
        for (const auto& aa : assoc[i]) for (const auto& ab : assoc[j]) for (const auto& ac : assoc[m]) {
          const int ka = aa.landmark, kb = ab.landmark, kc = ac.landmark;
          if (ka == kb || ka == kc || kb == kc) continue;
          const Landmark& A = map[static_cast<std::size_t>(ka)];
          const Landmark& B = map[static_cast<std::size_t>(kb)];
          const Landmark& C = map[static_cast<std::size_t>(kc)];
          for (double s1 : {1.0, -1.0}) for (double s2 : {1.0, -1.0}) {
            double o1x, o1y, o2x, o2y;
            if (!centre(A, B, gij, s1, o1x, o1y) || !centre(A, C, gim, s2, o2x, o2y)) continue;
            const double ux = o2x - o1x, uy = o2y - o1y, len = std::hypot(ux, uy);
            if (len < 1e-3) continue;  // both circles alike: the "danger circle", no fix
            // The second intersection of two circles through A: A mirrored across the line of centres.
            const double ex = ux / len, ey = uy / len, ax = A.x_m - o1x, ay = A.y_m - o1y;
            const double t = ax * ex + ay * ey;
            const double px = o1x + 2.0 * t * ex - ax, py = o1y + 2.0 * t * ey - ay;
            if (std::hypot(px - A.x_m, py - A.y_m) < 0.1 || !insideField(px, py, params)) continue;
            const double ba = bearingDeg(px, py, A.x_m, A.y_m);
            // Only the sign choice whose arcs reproduce both signed angles is the fix.
            if (angularDistance(bearingDeg(px, py, B.x_m, B.y_m) - ba, gij) > params.verify_deg) continue;
            if (angularDistance(bearingDeg(px, py, C.x_m, C.y_m) - ba, gim) > params.verify_deg) continue;
            raw.push_back({px, py, wrap360(ba - obs[i].bearing_deg), aa.weight * ab.weight * ac.weight, 1, 0, 0.0});
            if (static_cast<int>(raw.size()) >= params.max_candidates) return finish(obs, map, params, assoc, false, raw);
          }
        }
      }
    }
  }
  return finish(obs, map, params, assoc, false, raw);
}

RelocResult clusterCandidates(const std::vector<PoseCandidate>& raw, const RelocParams& params) {
  RelocResult res;
  res.raw_candidates = static_cast<int>(raw.size());
  if (raw.empty()) return res;
  const double r = params.cluster_radius_m, r2 = r * r;
  // Spatial hash with cells of one radius: neighbours lie in the 3 x 3 surrounding cells.
  auto cellOf = [r](double v) { return static_cast<std::int64_t>(std::floor(v / r)); };
  auto key = [](std::int64_t cx, std::int64_t cy) { return (cx + (1 << 20)) * (1LL << 21) + (cy + (1 << 20)); };
  std::vector<std::size_t> order(raw.size());
  std::vector<std::int64_t> keys(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) keys[i] = key(cellOf(raw[i].x_m), cellOf(raw[i].y_m));
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  std::vector<std::int64_t> sorted_keys(raw.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted_keys[i] = keys[order[i]];
  auto near = [&](const PoseCandidate& a, const PoseCandidate& b) {
    const double dx = a.x_m - b.x_m, dy = a.y_m - b.y_m;
    return dx * dx + dy * dy <= r2 && angularDistance(a.heading_deg, b.heading_deg) <= params.cluster_heading_deg;
  };
  std::vector<char> used(raw.size(), 0);
  // Calls f(j) for every unused candidate near the point (x, y, heading).
  auto forNeighbours = [&](const PoseCandidate& c, auto&& f) {
    const std::int64_t cx = cellOf(c.x_m), cy = cellOf(c.y_m);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto range = std::equal_range(sorted_keys.begin(), sorted_keys.end(), key(cx + dx, cy + dy));
        for (auto it = range.first; it != range.second; ++it) {
          const std::size_t j = order[static_cast<std::size_t>(it - sorted_keys.begin())];
          if (!used[j] && near(c, raw[j])) f(j);
        }
      }
  };
  std::vector<double> density(raw.size(), 0.0);
  for (std::size_t i = 0; i < raw.size(); ++i) forNeighbours(raw[i], [&](std::size_t j) { density[i] += raw[j].weight; });
  std::vector<std::size_t> by_density(raw.size());
  std::iota(by_density.begin(), by_density.end(), std::size_t{0});
  std::sort(by_density.begin(), by_density.end(), [&](std::size_t a, std::size_t b) { return density[a] > density[b]; });
  double total = 0.0;
  for (std::size_t seed : by_density) {
    if (used[seed]) continue;
    if (static_cast<int>(res.clusters.size()) >= params.max_clusters) break;
    // Mean shift from the densest remaining candidate: move to the weighted mean of its neighbours.
    PoseCandidate c = raw[seed];
    for (int it = 0; it < 3; ++it) {
      double sw = 0.0, sx = 0.0, sy = 0.0, shx = 0.0, shy = 0.0;
      forNeighbours(c, [&](std::size_t j) {
        const double w = raw[j].weight;
        sw += w; sx += w * raw[j].x_m; sy += w * raw[j].y_m;
        shx += w * std::cos(raw[j].heading_deg * kRadPerDeg); shy += w * std::sin(raw[j].heading_deg * kRadPerDeg);
      });
      if (sw <= 0.0) break;
      c.x_m = sx / sw; c.y_m = sy / sw; c.heading_deg = wrap360(std::atan2(shy, shx) * kDegPerRad);
    }
    double w = 0.0;
    int votes = 0;
    forNeighbours(c, [&](std::size_t j) { w += raw[j].weight; ++votes; used[j] = 1; });
    if (votes == 0) { used[seed] = 1; w = raw[seed].weight; votes = 1; }
    c.weight = w;
    c.votes = votes;
    total += w;
    res.clusters.push_back(c);
  }
  std::sort(res.clusters.begin(), res.clusters.end(), [](const PoseCandidate& a, const PoseCandidate& b) { return a.weight > b.weight; });
  for (PoseCandidate& c : res.clusters) c.weight = total > 0.0 ? c.weight / total : 0.0;
  const auto& cl = res.clusters;
  res.dominant = !cl.empty() && cl[0].votes >= params.min_cluster_votes &&
                 (cl.size() == 1 || cl[0].weight >= params.dominance_ratio * cl[1].weight);
  return res;
}

}  // namespace natlm::landmarks
