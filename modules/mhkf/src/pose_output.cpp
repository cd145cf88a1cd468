// The filter's set as PoseHypotheses (pose_output.hpp).
#include "natlm/mhkf/pose_output.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "natlm/core/angles.hpp"

namespace natlm::mhkf {

void toPoseHypotheses(const Mhkf& filter, PoseHypotheses& out) {
  const auto hs = filter.hypotheses();
  std::array<int, Mhkf::kCapacity> order{};
  const int n = static_cast<int>(hs.size());
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  // The output (best(): the heaviest verified hypothesis) first, then by weight.
  const std::uint32_t best_id = filter.best().id;
  std::sort(order.begin(), order.begin() + n, [&](int a, int b) {
    const Hypothesis &ha = hs[static_cast<std::size_t>(a)], &hb = hs[static_cast<std::size_t>(b)];
    if ((ha.id == best_id) != (hb.id == best_id)) return ha.id == best_id;
    return ha.weight > hb.weight;
  });
  out.n = std::min(n, PoseHypotheses::kMax);
  out.stamp_us = filter.now_us();
  double sum = 0.0;
  for (int i = 0; i < out.n; ++i)
    sum += hs[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])].weight;
  for (int i = 0; i < out.n; ++i) {
    const Hypothesis& s = hs[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
    PoseHypothesis& p = out.hypotheses[static_cast<std::size_t>(i)];
    p.weight = static_cast<float>(sum > 0.0 ? s.weight / sum : 1.0 / out.n);
    p.x_m = static_cast<float>(s.mean.x());
    p.y_m = static_cast<float>(s.mean.y());
    p.theta_deg = static_cast<float>(s.headingDeg());
    if (p.theta_deg >= 360.0f) p.theta_deg = 0.0f;
    const double k = kDegPerRad;
    p.cov = {static_cast<float>(s.cov(0, 0)),     static_cast<float>(s.cov(0, 1)),
             static_cast<float>(s.cov(0, 2) * k), static_cast<float>(s.cov(1, 1)),
             static_cast<float>(s.cov(1, 2) * k), static_cast<float>(s.cov(2, 2) * k * k)};
  }
}

int toPoseCandidates(const PoseHypotheses& in, std::span<PoseCandidate> out) {
  const int n = std::min({in.n, PoseHypotheses::kMax, static_cast<int>(out.size())});
  for (int i = 0; i < n; ++i) {
    const PoseHypothesis& p = in.hypotheses[static_cast<std::size_t>(i)];
    // The candidate's own spread: the larger position sigma, the heading sigma (cov in deg^2).
    out[static_cast<std::size_t>(i)] = {
        p.weight,
        p.x_m,
        p.y_m,
        p.theta_deg,
        std::sqrt(std::max({static_cast<double>(p.cov[0]), static_cast<double>(p.cov[3]), 1e-12})),
        std::sqrt(std::max(static_cast<double>(p.cov[5]), 1e-12))};
  }
  return std::max(n, 0);
}

}  // namespace natlm::mhkf
