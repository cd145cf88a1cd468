// Verification of pose hypotheses (hypothesise and verify, as RANSAC does): every cluster of
// candidates is only a guess at the pose, so it is refined and then scored against ALL the
// observations, not just the pairs that produced it. The source report (appendix 8.1.1 step 9)
// took the densest cluster; on natural scenes the densest cluster is often made of wrong
// associations between similar colours, while the true pose is the one whose predicted bearings
// explain the most observations.
#include <algorithm>
#include <cmath>

#include "reloc_detail.hpp"

namespace natlm::landmarks::detail {
namespace {

struct Inlier {
  int obs = 0, landmark = 0;
  double weight = 1.0;
};

// Relative bearing error of observation `o` if it were landmark `l`, seen from pose `c`, degrees.
double bearingError(const PoseCandidate& c, const Observation& o, const Landmark& l) {
  return wrap180(bearingDeg(c.x_m, c.y_m, l.x_m, l.y_m) - c.heading_deg - o.bearing_deg);
}

// For each observation the associated landmark with the smallest bearing error within the gate.
int inliersOf(const PoseCandidate& c, const std::vector<Observation>& obs, const std::vector<Landmark>& map,
              const std::vector<std::vector<Association>>& assoc, double gate_deg, std::vector<Inlier>& out) {
  out.clear();
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const Association* best = nullptr;
    double best_e = gate_deg;
    for (const Association& a : assoc[i]) {
      const double e = std::fabs(bearingError(c, obs[i], map[static_cast<std::size_t>(a.landmark)]));
      if (e <= best_e) { best_e = e; best = &a; }
    }
    // Weight: colour agreement x a Gaussian kernel of width gate / 3 (iteratively reweighted least
    // squares: the fit then climbs the same robust score the hypotheses are ranked by).
    const double k = 3.0 * best_e / std::max(gate_deg, 1e-9);
    if (best) out.push_back({static_cast<int>(i), best->landmark, best->weight * std::exp(-0.5 * k * k)});
  }
  return static_cast<int>(out.size());
}

// Soft support: each observation adds colour weight x exp(-e^2 / (2 sigma^2)) for its best
// landmark within 3 sigma. Counts hard inliers (within 2 sigma) in `hard`. With a miss penalty,
// every map landmark the pose predicts inside the observed bearing span [lo, hi] that no
// observation of its kind explains costs `miss`: negative evidence, which a wrong pose that
// happens to line up some similar colours pays for and the true pose mostly does not.
double softScore(const PoseCandidate& c, const std::vector<Observation>& obs, const std::vector<Landmark>& map,
                 const std::vector<std::vector<Association>>& assoc, double sigma_deg, int& hard, double miss = 0.0,
                 double lo_deg = 0.0, double hi_deg = 0.0, double max_range_m = 0.0) {
  double s = 0.0;
  hard = 0;
  const double gate = 3.0 * sigma_deg;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    double best = 0.0, best_e = gate;
    for (const Association& a : assoc[i]) {
      const double e = std::fabs(bearingError(c, obs[i], map[static_cast<std::size_t>(a.landmark)]));
      if (e > gate) continue;
      best = std::max(best, a.weight * std::exp(-0.5 * e * e / (sigma_deg * sigma_deg)));
      best_e = std::min(best_e, e);
    }
    s += best;
    if (best_e <= 2.0 * sigma_deg) ++hard;
  }
  if (miss <= 0.0) return s;
  for (const Landmark& l : map) {
    if (std::hypot(l.x_m - c.x_m, l.y_m - c.y_m) > max_range_m) continue;
    const double b = wrap180(bearingDeg(c.x_m, c.y_m, l.x_m, l.y_m) - c.heading_deg);
    if (b < lo_deg || b > hi_deg) continue;
    const bool seen = std::any_of(obs.begin(), obs.end(), [&](const Observation& o) {
      return o.kind == l.kind && angularDistance(b, o.bearing_deg) <= gate;
    });
    if (!seen) s -= miss;
  }
  return s;
}

// One weighted Gauss-Newton step on (x, y, heading): residual r = bearing(P -> L) - heading - beta
// (radians), dr/dx = (Ly - y) / d^2, dr/dy = -(Lx - x) / d^2, dr/dheading = -1. A heading prior
// adds the row (heading - h0) * prior_scale. Returns false for a singular or wild step.
bool gaussNewtonStep(PoseCandidate& c, const std::vector<Inlier>& in, const std::vector<Observation>& obs,
                     const std::vector<Landmark>& map, bool prior, double h0_deg, double prior_scale) {
  double a[3][3] = {}, b[3] = {};
  auto add = [&](const double j[3], double r, double w) {
    for (int u = 0; u < 3; ++u) {
      b[u] -= w * j[u] * r;
      for (int v = 0; v < 3; ++v) a[u][v] += w * j[u] * j[v];
    }
  };
  for (const Inlier& q : in) {
    const Landmark& l = map[static_cast<std::size_t>(q.landmark)];
    const double dx = l.x_m - c.x_m, dy = l.y_m - c.y_m, d2 = std::max(dx * dx + dy * dy, 1e-6);
    const double r = bearingError(c, obs[static_cast<std::size_t>(q.obs)], l) * kRadPerDeg;
    const double j[3] = {dy / d2, -dx / d2, -1.0};
    add(j, r, q.weight);
  }
  if (prior) {
    const double j[3] = {0.0, 0.0, prior_scale};
    add(j, wrap180(c.heading_deg - h0_deg) * kRadPerDeg * prior_scale, 1.0);
  }
  // The 3 x 3 normal equations by Cramer's rule (tiny; singular cases are skipped).
  auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double det = det3(a);
  if (std::fabs(det) < 1e-12) return false;
  double step[3];
  for (int col = 0; col < 3; ++col) {
    double m[3][3];
    for (int u = 0; u < 3; ++u)
      for (int v = 0; v < 3; ++v) m[u][v] = v == col ? b[u] : a[u][v];
    step[col] = det3(m) / det;
  }
  if (std::hypot(step[0], step[1]) > 1.0) return false;  // a wild step: keep the estimate
  c.x_m += step[0];
  c.y_m += step[1];
  c.heading_deg = wrap360(c.heading_deg + step[2] * kDegPerRad);
  return std::hypot(step[0], step[1]) >= 1e-4 || std::fabs(step[2]) >= 1e-5;
}

// Refines one hypothesis: with a heading prior, first the heading offset that explains the most
// observations (a 3 deg heading error shifts every bearing alike, and the candidates with it),
// then Gauss-Newton on x, y and heading with a gate that narrows geometrically from
// refine_gate_deg to 3 inlier sigmas (first gather the inliers near the hypothesis, then fit only
// the ones that agree closely: one wrong association within a wide gate pulls the fit by metres).
void refineOne(PoseCandidate& c, const std::vector<Observation>& obs, const std::vector<Landmark>& map,
               const std::vector<std::vector<Association>>& assoc, const RelocParams& p, bool prior, double h0,
               std::vector<Inlier>& in) {
  const double sigma = p.inlier_sigma_deg, wide = std::max(0.5 * p.refine_gate_deg, sigma);
  if (prior && p.heading_sigma_deg > 0.0) {
    const double span = 3.0 * p.heading_sigma_deg, step = 0.25 * wide;
    double best = -1.0, best_h = c.heading_deg;
    int hard = 0;
    for (double off = -span; off <= span + 1e-9; off += step) {
      PoseCandidate t = c;
      t.heading_deg = wrap360(h0 + off);
      const double s = softScore(t, obs, map, assoc, wide, hard);
      if (s > best + 1e-9 || (std::fabs(s - best) <= 1e-9 && std::fabs(off) < angularDistance(best_h, h0))) {
        best = s;
        best_h = t.heading_deg;
      }
    }
    c.heading_deg = best_h;
  }
  const double prior_scale = p.heading_sigma_deg > 0.0 ? sigma / p.heading_sigma_deg : 0.0;
  const double narrow = std::min(p.refine_gate_deg, 3.0 * sigma);
  const int n = p.refine_iterations;
  // Keep the pose with the best score seen: a Gauss-Newton step may still lose support.
  int hard = 0;
  PoseCandidate best = c;
  best.score = softScore(c, obs, map, assoc, sigma, hard);
  for (int it = 0; it < n; ++it) {
    const double t = n > 2 ? std::min(1.0, static_cast<double>(it) / (n - 2)) : 1.0;
    const double gate = p.refine_gate_deg * std::pow(narrow / p.refine_gate_deg, t);
    if (inliersOf(c, obs, map, assoc, gate, in) < 3) break;
    const bool moved = gaussNewtonStep(c, in, obs, map, prior && prior_scale > 0.0, h0, prior_scale);
    c.score = softScore(c, obs, map, assoc, sigma, hard);
    if (c.score > best.score) best = c;
    if (!moved && t >= 1.0) break;
  }
  c = best;
  c.score = softScore(c, obs, map, assoc, sigma, hard);
  c.inliers = hard;
  if (p.miss_penalty > 0.0 && !obs.empty()) {
    // The observed span, less a margin: features at the image border are often cut.
    double lo = obs[0].bearing_deg, hi = lo;
    for (const Observation& o : obs) { lo = std::min(lo, o.bearing_deg); hi = std::max(hi, o.bearing_deg); }
    c.score = std::max(0.0, softScore(c, obs, map, assoc, sigma, hard, p.miss_penalty, lo + 1.0, hi - 1.0,
                                      p.miss_range_m));
  }
  // A pose that needs a heading far outside the hypothesis' error, or lies off the field, is not it.
  if ((prior && p.heading_sigma_deg > 0.0 && angularDistance(c.heading_deg, h0) > 3.0 * p.heading_sigma_deg) ||
      !insideField(c.x_m, c.y_m, p))
    c.score = 0.0;
}

}  // namespace

void verifyClusters(const std::vector<Observation>& obs, const std::vector<Landmark>& map,
                    const std::vector<std::vector<Association>>& assoc, const RelocParams& params, bool heading_prior,
                    RelocResult& result) {
  if (result.clusters.empty()) return;
  std::vector<Inlier> in;
  in.reserve(obs.size());
  for (PoseCandidate& c : result.clusters) {
    const double h0 = c.heading_deg;  // the hypothesis' heading: every candidate of a cluster shares it
    refineOne(c, obs, map, assoc, params, heading_prior, h0, in);
  }
  // Rank by support over all observations; raw votes break ties.
  std::stable_sort(result.clusters.begin(), result.clusters.end(), [](const PoseCandidate& a, const PoseCandidate& b) {
    return a.score != b.score ? a.score > b.score : a.votes > b.votes;
  });
  // Clusters that refined onto the same pose are one hypothesis.
  std::vector<PoseCandidate> merged;
  for (const PoseCandidate& c : result.clusters) {
    auto same = std::find_if(merged.begin(), merged.end(), [&](const PoseCandidate& m) {
      return std::hypot(m.x_m - c.x_m, m.y_m - c.y_m) <= params.cluster_radius_m &&
             angularDistance(m.heading_deg, c.heading_deg) <= params.cluster_heading_deg;
    });
    if (same == merged.end()) merged.push_back(c);
    else same->votes += c.votes;
  }
  result.clusters = std::move(merged);
  double total = 0.0;
  for (const PoseCandidate& c : result.clusters) total += c.score;
  for (PoseCandidate& c : result.clusters) c.weight = total > 0.0 ? c.score / total : 0.0;
  const auto& cl = result.clusters;
  result.dominant = total > 0.0 && cl[0].inliers >= params.min_inliers &&
                    (cl.size() == 1 || cl[0].score >= params.dominance_ratio * cl[1].score);
}

}  // namespace natlm::landmarks::detail
