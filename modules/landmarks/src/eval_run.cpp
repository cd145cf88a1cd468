#include "eval_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "eval_map.hpp"
#include "natlm/core/angles.hpp"

namespace natlm::landmarks::eval {

SceneStats runScene(Scene& scene, const LandmarksParams& params, const EvalOptions& opt) {
  SceneStats st;
  Draw draw(opt.seed);
  const double hl = scene.fieldHalfLength(), hw = scene.fieldHalfWidth();
  BandExtractor extractor(params.bands);
  HorizonScan sa;
  sa.reserve(9, 1024);
  std::vector<ColourBand> ba;
  // 1. Mapping (steps 1-7), then the maps: the ring's and relocalisation's.
  std::vector<Landmark> map, reloc_map;
  splitMaps(mapScene(scene, params, opt, draw, st), params, map, reloc_map);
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
    // The head pans in 40-degree steps: 0, +40, -40, +80, -80 (a Nao's head yaw reaches +-119 deg).
    static constexpr double kPanDeg[] = {0.0, 40.0, -40.0, 80.0, -80.0};
    const int nv = std::clamp(opt.views, 1, 5);  // 1, 3 or 5 (the CLI checks)
    for (int v = 0; v < nv; ++v) {
      const double off = kPanDeg[v];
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
  const RingAccuracy acc = ringAccuracy(scene, dist, res);
  st.ring_coverage = acc.coverage;
  st.ring_median_error_m = acc.median_error_m;
  std::vector<double> truths;
  for (int k = 0; k < bins; ++k) {
    const double tr = scene.rangeFromCentre(k * res);
    if (std::isfinite(tr)) truths.push_back(tr);
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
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
