#include "eval_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "natlm/core/angles.hpp"

namespace natlm::landmarks::eval {
namespace {

// Portable draws (the standard distributions differ between libraries).
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : e_(seed) {}
  double uniform() { return static_cast<double>(e_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  double normal(double sigma) {
    const double u1 = std::max(uniform(), 1e-300), u2 = uniform();
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  std::uint64_t seed() { return e_(); }

 private:
  std::mt19937_64 e_;
};

// How far a landmark lies from where the true ray from `p` towards it meets the static world; the
// smallest over +-0.3 deg, as the ray through an edge may graze either side of it.
double radialError(const Scene& s, const Pose2& p, const Landmark& l) {
  const double b = std::atan2(l.y_m - p.y_m, l.x_m - p.x_m) * kDegPerRad;
  const double r = std::hypot(l.x_m - p.x_m, l.y_m - p.y_m);
  double best = 1e9;
  for (double d : {-0.3, 0.0, 0.3}) {
    const double t = s.range(p.x_m, p.y_m, b + d);
    if (std::isfinite(t)) best = std::min(best, std::fabs(t - r));
  }
  return best;
}

Pose2 noisy(const Pose2& p, Draw& d, const EvalOptions& o) {
  return {p.x_m + d.normal(o.pose_noise_m), p.y_m + d.normal(o.pose_noise_m), p.heading_deg + d.normal(o.pose_noise_deg)};
}

double bearingTo(double fx, double fy, double tx, double ty) { return std::atan2(ty - fy, tx - fx) * kDegPerRad; }

}  // namespace

SceneStats runScene(Scene& scene, const LandmarksParams& params, const EvalOptions& opt) {
  SceneStats st;
  Draw draw(opt.seed);
  const double hl = scene.fieldHalfLength(), hw = scene.fieldHalfWidth();
  BandExtractor extractor(params.bands);
  BandMatcher matcher(params.matching);
  HorizonScan sa, sb;
  sa.reserve(9, 1024);
  sb.reserve(9, 1024);
  std::vector<ColourBand> ba, bb;
  std::vector<Landmark> map, lm, lm_report;

  // 1. Mapping: pairs of robots side by side (baseline 1.5..3 m) both looking at one spot of the
  //    surroundings, in directions spread around the circle (appendix 8.1.1 step 1).
  for (int k = 0; k < opt.mapping_pairs; ++k) {
    const double phi = 360.0 * k / opt.mapping_pairs + draw.uniform(-5.0, 5.0);
    const double mx = draw.uniform(-hl + 0.5, hl - 0.5), my = draw.uniform(-hw + 0.5, hw - 0.5);
    const double base = draw.uniform(1.5, 3.0);
    const double nx = -std::sin(phi * kRadPerDeg), ny = std::cos(phi * kRadPerDeg);
    auto clampX = [&](double v) { return std::clamp(v, -hl, hl); };
    auto clampY = [&](double v) { return std::clamp(v, -hw, hw); };
    Pose2 ta{clampX(mx + 0.5 * base * nx), clampY(my + 0.5 * base * ny), 0.0};
    Pose2 tb{clampX(mx - 0.5 * base * nx), clampY(my - 0.5 * base * ny), 0.0};
    double r = scene.range(mx, my, phi);
    if (!std::isfinite(r)) r = 6.0;
    const double tx = mx + r * std::cos(phi * kRadPerDeg), ty = my + r * std::sin(phi * kRadPerDeg);
    ta.heading_deg = wrap360(bearingTo(ta.x_m, ta.y_m, tx, ty) + draw.uniform(-5.0, 5.0));
    tb.heading_deg = wrap360(bearingTo(tb.x_m, tb.y_m, tx, ty) + draw.uniform(-5.0, 5.0));
    const std::uint64_t shared = draw.seed();
    scene.scan(ta, draw.seed(), shared, sa);
    scene.scan(tb, draw.seed(), shared, sb);
    extractor.extract(sa, ba);
    extractor.extract(sb, bb);
    // The poses the robots believe ("hard-coded", report 8.1.3 names their error).
    const Pose2 ka = noisy(ta, draw, opt), kb = noisy(tb, draw, opt);
    lm.clear();
    lm_report.clear();
    const PairGate gate = params.use_gate ? triangulationGate(ka, ba, kb, bb, params.triangulation) : PairGate{};
    const MatchResult& m = matcher.match(ba, bb, gate);
    triangulatePairs(ka, ba, kb, bb, m.pairs, params.triangulation, params.use_edges, lm);
    // The report's pipeline: its edit distance, band centres only.
    const MatchResult mr = editDistanceReport(ba, bb, params.matching.colour_threshold);
    triangulatePairs(ka, ba, kb, bb, mr.pairs, params.triangulation, false, lm_report);
    auto score = [&](const Landmark& l) { return std::max(radialError(scene, ta, l), radialError(scene, tb, l)); };
    auto isNear = [&](const Landmark& l) { return l.range_a_m <= opt.near_m && l.range_b_m <= opt.near_m; };
    for (const Landmark& l : lm) {
      const double e = score(l);
      if (opt.verbose)
        std::fprintf(stderr, "  landmark %d (%d,%d) at %.2f %.2f ranges %.2f %.2f angle %.1f: error %.2f m\n",
                     static_cast<int>(l.kind), l.band_a, l.band_b, l.x_m, l.y_m, l.range_a_m, l.range_b_m,
                     l.intersection_angle_deg, e);
      st.err_clean_all.push_back(e);
      if (!isNear(l)) continue;
      st.err_clean.push_back(e);
      (l.kind == FeatureKind::kCentre ? st.err_clean_centres : st.err_clean_edges).push_back(e);
    }
    for (const Landmark& l : lm_report)
      if (isNear(l)) st.err_report.push_back(score(l));
    map.insert(map.end(), lm.begin(), lm.end());
    if (opt.verbose) {
      for (const auto* bs : {&ba, &bb}) {
        for (const ColourBand& c : *bs)
          std::fprintf(stderr, "  [%6.1f %6.1f] %c%c Y%5.1f U%5.1f V%5.1f\n", c.bearing_left_deg, c.bearing_right_deg,
                       c.open_left ? '<' : '|', c.open_right ? '>' : '|', c.y, c.u, c.v);
        std::fprintf(stderr, "  --\n");
      }
    }
    if (opt.verbose)
      std::fprintf(stderr, "poses (%.2f %.2f %.1f) (%.2f %.2f %.1f)\n", ta.x_m, ta.y_m, ta.heading_deg, tb.x_m, tb.y_m, tb.heading_deg);
    if (opt.verbose)
      std::fprintf(stderr, "pair %2d: bands %zu / %zu, edges %zu, matched %zu (report %zu), landmarks %zu (report %zu)\n", k,
                   ba.size(), bb.size(), extractor.edges().size(), m.pairs.size(), mr.pairs.size(), lm.size(),
                   lm_report.size());
  }
  // Fuse repeated sightings; relocalise from the landmarks enough pairs agree on.
  // The ring keeps map.min_support; relocalisation has its own (it verifies every pose against
  // all observations, so it tolerates the odd wrong landmark and gains from a denser map).
  MapParams fuse_all = params.map;
  fuse_all.min_support = 1;
  const std::vector<Landmark> fused = fuseLandmarks(map, fuse_all);
  std::vector<Landmark> reloc_map;
  map.clear();
  for (const Landmark& l : fused) {
    if (l.support >= params.map.min_support) map.push_back(l);
    if (l.support >= params.relocalisation.min_support) reloc_map.push_back(l);
  }
  st.map_size = static_cast<int>(map.size());

  // 2. Relocalisation from random field poses (steps 8-9).
  std::vector<Observation> obs, part;
  RelocParams rp = params.relocalisation;
  rp.field_half_length_m = hl;
  rp.field_half_width_m = hw;
  for (int t = 0; t < opt.trials; ++t) {
    const Pose2 truth{draw.uniform(-hl, hl), draw.uniform(-hw, hw), draw.uniform(0.0, 360.0)};
    obs.clear();
    const std::uint64_t shared = draw.seed();
    const int nv = opt.views >= 3 ? 3 : 1;
    for (int v = 0; v < nv; ++v) {
      const double off = v == 0 ? 0.0 : (v == 1 ? 40.0 : -40.0);
      scene.scan({truth.x_m, truth.y_m, wrap360(truth.heading_deg + off)}, draw.seed(), shared, sa);
      extractor.extract(sa, ba);
      observationsFromBands(ba, params.use_edges, part);
      for (Observation& o : part) o.bearing_deg += off;
      obs.insert(obs.end(), part.begin(), part.end());
    }
    const double h = wrap360(truth.heading_deg + draw.normal(opt.heading_sigma_deg));
    const RelocResult r = relocaliseWithHeading(obs, reloc_map, {{h, 1.0}}, rp);
    ++st.trials;
    st.raw_candidates.push_back(r.raw_candidates);
    if (r.raw_candidates == 0) ++st.no_candidates;
    if (opt.verbose)
      std::fprintf(stderr, "trial %3d: obs %zu, candidates %d, clusters %zu, best err %.2f m\n", t, obs.size(),
                   r.raw_candidates, r.clusters.size(),
                   r.clusters.empty() ? -1.0 : std::hypot(r.clusters[0].x_m - truth.x_m, r.clusters[0].y_m - truth.y_m));
    if (r.dominant) ++st.dominant;
    const bool ok = !r.clusters.empty() &&
                    std::hypot(r.clusters[0].x_m - truth.x_m, r.clusters[0].y_m - truth.y_m) <= 0.30;
    if (ok) ++st.ok;
    if (ok && r.dominant) ++st.ok_when_dominant;
    if (opt.no_heading) {
      const RelocResult c = relocaliseWithoutHeading(obs, reloc_map, rp);
      if (!c.clusters.empty() && std::hypot(c.clusters[0].x_m - truth.x_m, c.clusters[0].y_m - truth.y_m) <= 0.30)
        ++st.ok_noheading;
    }
  }

  // 3. Ring distances from the map, against the true distance of the static world from the centre.
  const int bins = 1440;
  const double res = 0.25;
  const std::vector<float> dist = ringDistances(map, bins, res, params.ring_distance);
  std::vector<double> derr, truths;
  for (int k = 0; k < bins; ++k) {
    const double tr = scene.range(0.0, 0.0, k * res);
    if (std::isfinite(tr)) truths.push_back(tr);
    if (dist[static_cast<std::size_t>(k)] <= 0.0f || !std::isfinite(tr)) continue;
    derr.push_back(std::fabs(dist[static_cast<std::size_t>(k)] - tr));
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  st.ring_coverage = static_cast<double>(derr.size()) / bins;
  st.ring_median_error_m = median(derr);
  // 4. Centre-heading of poses away from the centre: with the ring's distances, with one constant
  //    distance (the median true distance: the best constant there is) and with none (= heading).
  const double constant = median(truths);
  const std::vector<float> flat(static_cast<std::size_t>(bins), static_cast<float>(constant));
  for (int t = 0; t < opt.trials; ++t) {
    double x = 0.0, y = 0.0;
    do {
      x = draw.uniform(-hl, hl);
      y = draw.uniform(-hw, hw);
    } while (std::hypot(x, y) <= 2.0);
    const double h = draw.uniform(0.0, 360.0);
    const double r = scene.range(x, y, h);
    if (!std::isfinite(r)) continue;
    const double truth = wrap360(std::atan2(y + r * std::sin(h * kRadPerDeg), x + r * std::cos(h * kRadPerDeg)) * kDegPerRad);
    st.ch_err_distances.push_back(angularDistance(centreHeadingFromPose(dist, res, x, y, h, constant), truth));
    st.ch_err_constant.push_back(angularDistance(centreHeadingFromPose(flat, res, x, y, h), truth));
    st.ch_err_heading.push_back(angularDistance(h, truth));
  }
  return st;
}

}  // namespace natlm::landmarks::eval
