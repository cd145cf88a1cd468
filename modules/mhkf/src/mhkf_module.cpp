#include "natlm/mhkf/mhkf_module.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"

namespace natlm::mhkf {

bool PoseHypotheses::verify() const {
  if (count > kMax) return false;
  double sum = 0.0;
  for (int i = 0; i < count; ++i) {
    const PoseHypothesis& p = h[static_cast<std::size_t>(i)];
    if (!std::isfinite(p.weight) || p.weight < 0.0f || p.weight > 1.0f + 1e-4f) return false;
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.theta_deg)) return false;
    if (p.theta_deg < 0.0f || p.theta_deg >= 360.0f) return false;
    for (float c : p.cov)
      if (!std::isfinite(c)) return false;
    if (p.cov[0] < 0.0f || p.cov[3] < 0.0f || p.cov[5] < 0.0f) return false;
    sum += p.weight;
  }
  return count == 0 || std::fabs(sum - 1.0) < 1e-3;
}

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
  out.count = static_cast<std::uint8_t>(std::min(n, PoseHypotheses::kMax));
  out.stamp_us = filter.now_us();
  double sum = 0.0;
  for (int i = 0; i < out.count; ++i) sum += hs[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])].weight;
  for (int i = 0; i < out.count; ++i) {
    const Hypothesis& s = hs[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
    PoseHypothesis& p = out.h[static_cast<std::size_t>(i)];
    p.weight = static_cast<float>(sum > 0.0 ? s.weight / sum : 1.0 / out.count);
    p.x_m = static_cast<float>(s.mean.x());
    p.y_m = static_cast<float>(s.mean.y());
    p.theta_deg = static_cast<float>(s.headingDeg());
    if (p.theta_deg >= 360.0f) p.theta_deg = 0.0f;
    const double k = kDegPerRad;
    p.cov = {static_cast<float>(s.cov(0, 0)), static_cast<float>(s.cov(0, 1)), static_cast<float>(s.cov(0, 2) * k),
             static_cast<float>(s.cov(1, 1)), static_cast<float>(s.cov(1, 2) * k), static_cast<float>(s.cov(2, 2) * k * k)};
  }
}

MhkfModule::MhkfModule(const Config& cfg, std::uint8_t player) : MhkfModule(loadParams(cfg), player) {}

MhkfModule::MhkfModule(const MhkfParams& params, std::uint8_t player) : filter_(params) { out_.player = player; }

void MhkfModule::onOdometry(const Odometry& odom, std::int64_t stamp_us) { status_ |= filter_.predict(odom, stamp_us).flags; }
void MhkfModule::onMissingOdometry(std::int64_t stamp_us) { status_ |= filter_.predictNoOdometry(stamp_us).flags; }
void MhkfModule::onFeatures(std::span<const FieldFeature> features) { status_ |= filter_.updateFeatures(features).flags; }
void MhkfModule::onHeading(const HeadingLikelihood& h) { status_ |= filter_.updateHeading(h).flags; }
void MhkfModule::onPoseCandidates(const PoseHypotheses& msg) {
  if (!msg.verify()) {
    status_ |= kRejectedInput;
    return;
  }
  std::array<PoseCandidate, PoseHypotheses::kMax> c{};
  const int n = std::min<int>(msg.count, PoseHypotheses::kMax);
  for (int i = 0; i < n; ++i) {
    const PoseHypothesis& p = msg.h[static_cast<std::size_t>(i)];
    // The candidate's own spread: the larger position sigma, the heading sigma (cov in deg^2).
    c[static_cast<std::size_t>(i)] = {p.weight, p.x_m, p.y_m, p.theta_deg,
                                      std::sqrt(std::max({static_cast<double>(p.cov[0]), static_cast<double>(p.cov[3]), 1e-12})),
                                      std::sqrt(std::max(static_cast<double>(p.cov[5]), 1e-12))};
  }
  status_ |= filter_.updatePoseCandidates({c.data(), static_cast<std::size_t>(n)}).flags;
}

void MhkfModule::onPickedUp() {
  filter_.kidnapped();
  status_ |= kReseeded;
}

const PoseHypotheses& MhkfModule::tick() {
  toPoseHypotheses(filter_, out_);
  out_.status = status_;
  status_ = 0;
  return out_;
}

}  // namespace natlm::mhkf
