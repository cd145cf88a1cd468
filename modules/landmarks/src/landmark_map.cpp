#include "natlm/landmarks/landmark_map.hpp"

#include <algorithm>
#include <cmath>

namespace natlm::landmarks {

std::vector<Landmark> fuseLandmarks(const std::vector<Landmark>& in, const MapParams& params) {
  std::vector<Landmark> out;
  std::vector<double> wsum;  // accumulated inverse variance (trace) per fused landmark
  for (const Landmark& l : in) {
    const double w = 1.0 / std::max(l.cov[0] + l.cov[2], 1e-6);
    Landmark* best = nullptr;
    double best_d = params.fuse_radius_m;
    std::size_t best_i = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      Landmark& f = out[i];
      if (f.kind != l.kind) continue;
      const double colour = std::fabs(f.y - l.y) + std::fabs(f.u - l.u) + std::fabs(f.v - l.v);
      if (colour > params.colour_threshold) continue;
      const double d = std::hypot(f.x_m - l.x_m, f.y_m - l.y_m);
      if (d <= best_d) { best_d = d; best = &f; best_i = i; }
    }
    if (!best) {
      out.push_back(l);
      out.back().support = 1;
      wsum.push_back(w);
      continue;
    }
    // Weighted mean of position and colour; the covariance of the mean shrinks with the weights.
    const double w0 = wsum[best_i], t = w / (w0 + w);
    best->x_m += t * (l.x_m - best->x_m);
    best->y_m += t * (l.y_m - best->y_m);
    best->y += static_cast<float>(t) * (l.y - best->y);
    best->u += static_cast<float>(t) * (l.u - best->u);
    best->v += static_cast<float>(t) * (l.v - best->v);
    for (double& c : best->cov) c *= w0 / (w0 + w);
    wsum[best_i] = w0 + w;
    ++best->support;
  }
  out.erase(std::remove_if(out.begin(), out.end(), [&](const Landmark& l) { return l.support < params.min_support; }),
            out.end());
  return out;
}

}  // namespace natlm::landmarks
