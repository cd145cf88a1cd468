#include "eval_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "natlm/core/angles.hpp"
#include "natlm/landmarks/landmark_map.hpp"

namespace natlm::landmarks::eval {
namespace {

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
  return {p.x_m + d.normal(o.pose_noise_m), p.y_m + d.normal(o.pose_noise_m),
          p.heading_deg + d.normal(o.pose_noise_deg)};
}

double bearingTo(double fx, double fy, double tx, double ty) {
  return std::atan2(ty - fy, tx - fx) * kDegPerRad;
}

// Pan offset of mapping view v: 0, +pan, -pan, +2 pan, -2 pan, ...
double viewOffset(int v, double pan_deg) {
  if (v == 0) return 0.0;
  const int step = (v + 1) / 2;
  return (v % 2 == 1 ? 1.0 : -1.0) * step * pan_deg;
}

}  // namespace

std::vector<Landmark> mapScene(Scene& scene, const LandmarksParams& params, const EvalOptions& opt,
                               Draw& draw, SceneStats& st) {
  const double hl = scene.fieldHalfLength(), hw = scene.fieldHalfWidth();
  BandExtractor extractor(params.bands);
  BandMatcher matcher(params.matching);
  HorizonScan sa, sb;
  sa.reserve(9, 1024);
  sb.reserve(9, 1024);
  std::vector<ColourBand> ba, bb;
  std::vector<Landmark> map, lm, lm_report;
  const int views = std::max(1, opt.map_views);
  // Pairs of robots side by side (baseline 1.5..3 m) both looking at one spot of the
  // surroundings, in directions spread around the circle (appendix 8.1.1 step 1). With several
  // views each pair turns together to further spots (map_pan_deg apart): more of the
  // surroundings from the same known positions, so a denser map at the same accuracy.
  for (int k = 0; k < opt.mapping_pairs; ++k) {
    const double phi0 = 360.0 * k / opt.mapping_pairs + draw.uniform(-5.0, 5.0);
    const double mx = draw.uniform(-hl + 0.5, hl - 0.5), my = draw.uniform(-hw + 0.5, hw - 0.5);
    const double base = draw.uniform(1.5, 3.0);
    const double nx = -std::sin(phi0 * kRadPerDeg), ny = std::cos(phi0 * kRadPerDeg);
    auto clampX = [&](double v) { return std::clamp(v, -hl, hl); };
    auto clampY = [&](double v) { return std::clamp(v, -hw, hw); };
    Pose2 ta{clampX(mx + 0.5 * base * nx), clampY(my + 0.5 * base * ny), 0.0};
    Pose2 tb{clampX(mx - 0.5 * base * nx), clampY(my - 0.5 * base * ny), 0.0};
    for (int v = 0; v < views; ++v) {
      const double phi = phi0 + viewOffset(v, opt.map_pan_deg);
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
      const PairGate gate =
          params.use_gate ? triangulationGate(ka, ba, kb, bb, params.triangulation) : PairGate{};
      const MatchResult& m = matcher.match(ba, bb, gate);
      triangulatePairs(ka, ba, kb, bb, m.pairs, params.triangulation, params.use_edges, lm);
      // The report's pipeline: its edit distance, band centres only.
      const MatchResult mr = editDistanceReport(ba, bb, params.matching.colour_threshold);
      triangulatePairs(ka, ba, kb, bb, mr.pairs, params.triangulation, false, lm_report);
      auto score = [&](const Landmark& l) {
        return std::max(radialError(scene, ta, l), radialError(scene, tb, l));
      };
      auto isNear = [&](const Landmark& l) { return l.range_a_m <= opt.near_m && l.range_b_m <= opt.near_m; };
      for (const Landmark& l : lm) {
        const double e = score(l);
        st.err_clean_all.push_back(e);
        if (!isNear(l)) continue;
        st.err_clean.push_back(e);
        (l.kind == FeatureKind::kCentre ? st.err_clean_centres : st.err_clean_edges).push_back(e);
      }
      for (const Landmark& l : lm_report)
        if (isNear(l)) st.err_report.push_back(score(l));
      map.insert(map.end(), lm.begin(), lm.end());
      if (opt.verbose)
        std::fprintf(
            stderr,
            "pair %2d view %d: poses (%.2f %.2f %.1f) (%.2f %.2f %.1f), bands %zu / %zu, matched %zu "
            "(report %zu), landmarks %zu (report %zu)\n",
            k, v, ta.x_m, ta.y_m, ta.heading_deg, tb.x_m, tb.y_m, tb.heading_deg, ba.size(), bb.size(),
            m.pairs.size(), mr.pairs.size(), lm.size(), lm_report.size());
    }
  }
  return map;
}

void splitMaps(const std::vector<Landmark>& sightings, const LandmarksParams& params,
               std::vector<Landmark>& ring_map, std::vector<Landmark>& reloc_map) {
  // The ring keeps map.min_support; relocalisation has its own (it verifies every pose against
  // all observations, so it tolerates the odd wrong landmark and gains from a denser map).
  MapParams fuse_all = params.map;
  fuse_all.min_support = 1;
  ring_map.clear();
  reloc_map.clear();
  for (const Landmark& l : fuseLandmarks(sightings, fuse_all)) {
    if (l.support >= params.map.min_support) ring_map.push_back(l);
    if (l.support >= params.relocalisation.min_support) reloc_map.push_back(l);
  }
}

RingAccuracy ringAccuracy(const Scene& scene, const std::vector<float>& distance_m, double resolution_deg) {
  RingAccuracy a;
  std::vector<double> err;
  int known = 0;
  for (std::size_t k = 0; k < distance_m.size(); ++k) {
    if (!(distance_m[k] > 0.0f)) continue;
    ++known;
    const double tr = scene.rangeFromCentre(static_cast<double>(k) * resolution_deg);
    if (std::isfinite(tr)) err.push_back(std::fabs(distance_m[k] - tr));
  }
  if (!distance_m.empty()) a.coverage = static_cast<double>(known) / static_cast<double>(distance_m.size());
  a.compared = static_cast<int>(err.size());
  if (!err.empty()) {
    std::nth_element(err.begin(), err.begin() + static_cast<std::ptrdiff_t>(err.size() / 2), err.end());
    a.median_error_m = err[err.size() / 2];
  }
  return a;
}

void addMappingOptions(natlm::cli::po::options_description& desc, EvalOptions& opt) {
  namespace po = natlm::cli::po;
  const std::string pairs =
      "mapping robot pairs per world (default " + std::to_string(opt.mapping_pairs) + ")";
  desc.add_options()("pairs", po::value(&opt.mapping_pairs), pairs.c_str())(
      "map-views", po::value(&opt.map_views), "headings per mapping pair (default 1)")(
      "map-pan", po::value(&opt.map_pan_deg), "between those headings, degrees (default 40)");
}

}  // namespace natlm::landmarks::eval
