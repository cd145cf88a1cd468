// Mhkf: candidate poses from recognising the surroundings (the landmarks module's relocalisation,
// report appendix 8.1.1 step 9: "a candidate position ... from the cluster"). Each call is one
// measurement with ambiguous identity, like a field feature, but in the full state (x, y, theta)
// and not symmetric: a candidate set says which half of the field the robot stands on.
//
//   p(z | s) = p_out * u + (1 - p_out) * sum_c w_c N(z_c; s, P + R_c)
//
// with u uniform over the field (plus margin) and all headings. While seeding (after a kidnap) the
// candidates become the hypotheses; an unexplained heavy candidate otherwise only challenges the
// incumbent and has to be verified by features and heading likelihoods (mhkf_verify.cpp), since a
// relocalisation can be confidently wrong (similar colours, a moved object).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "natlm/core/angles.hpp"
#include "natlm/mhkf/mhkf.hpp"

namespace natlm::mhkf {
namespace {

double wrapPi(double a) { return wrap180(a * kDegPerRad) * kRadPerDeg; }

bool plausible(const PoseCandidate& c) {
  return std::isfinite(c.weight) && c.weight >= 0.0 && std::isfinite(c.x_m) && std::isfinite(c.y_m) &&
         std::isfinite(c.theta_deg) && std::fabs(c.x_m) < 100.0 && std::fabs(c.y_m) < 100.0 &&
         std::isfinite(c.sigma_xy_m) && c.sigma_xy_m > 0.0 && c.sigma_xy_m < 100.0 &&
         std::isfinite(c.sigma_theta_deg) && c.sigma_theta_deg > 0.0 && c.sigma_theta_deg <= 360.0;
}

}  // namespace

Status Mhkf::updatePoseCandidates(std::span<const PoseCandidate> candidates) {
  Status st;
  if (candidates.empty()) return st;
  bool ok = candidates.size() <= static_cast<std::size_t>(kMaxPoseCandidates);
  double wsum = 0.0;
  for (const PoseCandidate& c : candidates) {
    ok = ok && plausible(c);
    wsum += ok ? c.weight : 0.0;
  }
  if (!ok || !(wsum > 0.0)) {
    st.flags |= kRejectedInput;
    ++diag_.rejected_inputs;
    return st;
  }
  const int m = static_cast<int>(candidates.size());
  std::array<Eigen::Vector3d, kMaxPoseCandidates> z;
  std::array<Eigen::Matrix3d, kMaxPoseCandidates> r;
  std::array<double, kMaxPoseCandidates> w{};
  for (int c = 0; c < m; ++c) {
    const PoseCandidate& pc = candidates[static_cast<std::size_t>(c)];
    const auto k = static_cast<std::size_t>(c);
    const double sxy = std::max(pc.sigma_xy_m, params_.pose_min_sigma_xy_m);
    const double sth = std::max(pc.sigma_theta_deg, params_.pose_min_sigma_theta_deg) * kRadPerDeg;
    z[k] = Eigen::Vector3d(pc.x_m, pc.y_m, wrapPi(pc.theta_deg * kRadPerDeg));
    r[k] = Eigen::Vector3d(sxy * sxy, sxy * sxy, sth * sth).asDiagonal();
    w[k] = pc.weight / wsum;
  }
  ++diag_.pose_updates;

  if (needs_seed_) {
    // After a kidnap (or at start-up) the candidates are the best guess there is: they replace the
    // spread, heaviest first (as many as the working set holds; pruning keeps max_hypotheses).
    std::array<int, kMaxPoseCandidates> order{};
    for (int c = 0; c < m; ++c) order[static_cast<std::size_t>(c)] = c;
    std::sort(order.begin(), order.begin() + m,
              [&](int a, int b) { return w[static_cast<std::size_t>(a)] > w[static_cast<std::size_t>(b)]; });
    n_ = 0;
    for (int i = 0; i < m && n_ < kCapacity; ++i) {
      const auto k = static_cast<std::size_t>(order[static_cast<std::size_t>(i)]);
      if (w[k] <= 0.0) continue;
      Hypothesis& h = hyps_[static_cast<std::size_t>(n_++)];
      h = Hypothesis{};
      h.weight = w[k];
      h.mean = z[k];
      h.cov = r[k];
      h.id = next_id_++;
      h.origin = Origin::kPoseCandidate;
      h.born_us = now_us_;
    }
    needs_seed_ = false;
    keep_on_seed_ = false;
    clearTests();
    st.flags |= kReseeded;
    ++diag_.reseeds;
    ++diag_.pose_seeds;
    st.flags |= condition().flags;
    return st;
  }

  const double area = (params_.field_length_m + 2.0 * params_.field_margin_m) *
                      (params_.field_width_m + 2.0 * params_.field_margin_m);
  const double outlier = params_.pose_outlier_prob / (area * 2.0 * std::numbers::pi);
  const double norm3 = std::pow(2.0 * std::numbers::pi, 1.5);
  std::array<bool, kMaxPoseCandidates> explained{};
  for (int i = 0; i < n_; ++i) {
    Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
    double mix = 0.0, best_l = 0.0;
    int best = -1;
    Eigen::Vector3d best_nu = Eigen::Vector3d::Zero();
    Eigen::Matrix3d best_s = Eigen::Matrix3d::Identity();
    for (int c = 0; c < m; ++c) {
      const auto k = static_cast<std::size_t>(c);
      Eigen::Vector3d nu = z[k] - h.mean;
      nu.z() = wrapPi(nu.z());
      const Eigen::Matrix3d s = h.cov + r[k];
      const double det = s.determinant();
      if (!(det > 0.0)) continue;
      const double d2 = nu.dot(s.inverse() * nu);
      const double l = w[k] * std::exp(-0.5 * d2) / (norm3 * std::sqrt(det));
      mix += l;
      if (d2 > params_.pose_gate_chi2) continue;
      explained[k] = true;
      if (l > best_l) {
        best_l = l;
        best = c;
        best_nu = nu;
        best_s = s;
      }
    }
    h.weight *= outlier + (1.0 - params_.pose_outlier_prob) * mix;
    if (best < 0) continue;
    // EKF step with H = I: the best candidate in the gate is a direct measurement of the state.
    const Eigen::Matrix3d k = h.cov * best_s.inverse();
    h.mean += k * best_nu;
    const Eigen::Matrix3d ik = Eigen::Matrix3d::Identity() - k;
    h.cov = ik * h.cov * ik.transpose() + k * r[static_cast<std::size_t>(best)] * k.transpose();
  }
  normalise();
  // A heavy candidate that no hypothesis explains: the robot may not be where the filter thinks.
  // It competes as a challenger, as heavy as the candidate set's belief in it.
  for (int c = 0; c < m && n_ < kCapacity; ++c) {
    const auto k = static_cast<std::size_t>(c);
    if (explained[k] || w[k] < params_.pose_spawn_min_weight) continue;
    Hypothesis& h = hyps_[static_cast<std::size_t>(n_++)];
    h = Hypothesis{};
    h.weight = (1.0 - params_.pose_outlier_prob) * w[k];
    h.mean = z[k];
    h.cov = r[k];
    h.id = next_id_++;
    h.tentative = true;
    h.origin = Origin::kPoseCandidate;
    h.born_us = now_us_;
    st.flags |= kChallenged;
    ++diag_.pose_challengers;
  }
  protectIncumbent();
  st.flags |= condition().flags;
  return st;
}

}  // namespace natlm::mhkf
