// Mhkf: construction, prediction from odometry, and hypothesis management (repair, merge, prune).
#include "natlm/mhkf/mhkf.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "natlm/core/angles.hpp"

namespace natlm::mhkf {

namespace {
double wrapPi(double a) { return wrap180(a * kDegPerRad) * kRadPerDeg; }
bool finite(const Hypothesis& h) { return std::isfinite(h.weight) && h.mean.allFinite() && h.cov.allFinite(); }
}  // namespace

double Hypothesis::headingDeg() const { return wrap360(mean.z() * kDegPerRad); }

const char* originName(Origin o) {
  switch (o) {
    case Origin::kStart:
      return "start";
    case Origin::kSeed:
      return "seed";
    case Origin::kPickup:
      return "pick-up signal";
    case Origin::kFeatureSpawn:
      return "feature association";
    case Origin::kTwinHeading:
      return "heading vs mirrored twin";
    case Origin::kReseedHeading:
      return "heading contradiction";
    case Origin::kReseedFeatures:
      return "feature contradiction";
    case Origin::kPoseCandidate:
      return "relocalisation";
  }
  return "?";
}

Mhkf::Mhkf(const MhkfParams& params) : params_(params), outlier_share_(params.feature_outlier_prob) {
  resetUnknown();
}

void Mhkf::reset(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov) {
  n_ = 1;
  hyps_[0] = Hypothesis{1.0, mean, cov, next_id_++};
  hyps_[0].mean.z() = wrapPi(mean.z());
  needs_seed_ = false;
  keep_on_seed_ = false;
  clearTests();
}

void Mhkf::clearTests() {
  twin_llr_ = heading_off_llr_ = feature_off_llr_ = 0.0;
  tested_id_ = 0;
  contradiction_ = Origin::kStart;
}

void Mhkf::resetUnknown() {
  // An initial spread until the next features arrive: six positions over the field, two headings
  // each (broad, so nothing is ruled out); seedFrom() replaces them from what the robot sees.
  n_ = 0;
  const double hx = params_.field_length_m / 3.0, hy = params_.field_width_m / 4.0;
  const double sxy = std::min(params_.max_sigma_xy_m, 1.5), sth = std::numbers::pi / 2.0;
  for (int ix = -1; ix <= 1; ++ix)
    for (int iy = -1; iy <= 1; iy += 2)
      for (int it = 0; it < 2 && n_ < params_.max_hypotheses; ++it) {
        Hypothesis& h = hyps_[static_cast<std::size_t>(n_++)];
        h = Hypothesis{};
        h.weight = 1.0;
        h.mean = {hx * ix, hy * iy, it == 0 ? 0.0 : std::numbers::pi - 1e-9};
        h.cov = Eigen::Vector3d(sxy * sxy, sxy * sxy, sth * sth).asDiagonal();
        h.id = next_id_++;
      }
  normalise();
  needs_seed_ = true;
  keep_on_seed_ = false;
  seed_origin_ = Origin::kSeed;
  seed_nats_ = 0.0;
  seed_since_us_ = now_us_;
  n_recent_ = 0;  // what was seen before does not describe where the robot is now
  clearTests();
}

Status Mhkf::setHypotheses(std::span<const Hypothesis> hyps) {
  n_ = 0;
  for (const Hypothesis& h : hyps) {
    if (n_ == kCapacity) break;
    hyps_[static_cast<std::size_t>(n_)] = h;
    hyps_[static_cast<std::size_t>(n_++)].id = next_id_++;
  }
  needs_seed_ = false;
  keep_on_seed_ = false;
  clearTests();
  return condition();
}

void Mhkf::kidnapped() {
  ++diag_.reseeds;
  resetUnknown();
  seed_origin_ = Origin::kPickup;
}

const Hypothesis& Mhkf::best() const {
  const int inc = incumbentIndex();
  if (inc >= 0) return hyps_[static_cast<std::size_t>(inc)];
  int b = 0;
  for (int i = 1; i < n_; ++i)
    if (hyps_[static_cast<std::size_t>(i)].weight > hyps_[static_cast<std::size_t>(b)].weight) b = i;
  return hyps_[static_cast<std::size_t>(b)];
}

bool Mhkf::advanceTime(std::int64_t stamp_us, double& dt_s) {
  if (!have_time_) {
    have_time_ = true;
    now_us_ = stamp_us;
    dt_s = 0.0;
    return true;
  }
  if (stamp_us < now_us_) return false;  // time going backwards: out-of-order input
  dt_s = std::min(static_cast<double>(stamp_us - now_us_) * 1e-6, 5.0);
  now_us_ = stamp_us;
  return true;
}

void Mhkf::addProcessNoise(Hypothesis& h, double dt_s, double xy_sigma, double theta_sigma_rad) {
  // Isotropic in x-y, so it needs no rotation into the field frame.
  const double vxy = xy_sigma * xy_sigma, vth = theta_sigma_rad * theta_sigma_rad;
  (void)dt_s;
  h.cov(0, 0) += vxy;
  h.cov(1, 1) += vxy;
  h.cov(2, 2) += vth;
  // Cap: a hypothesis that drifted for a long time stays within the linearisable range.
  const double cap = params_.max_sigma_xy_m * params_.max_sigma_xy_m;
  for (int k = 0; k < 2; ++k)
    if (h.cov(k, k) > cap) {
      const double s = std::sqrt(cap / h.cov(k, k));
      h.cov.row(k) *= s;
      h.cov.col(k) *= s;
    }
  if (h.cov(2, 2) > std::numbers::pi * std::numbers::pi) {
    const double s = std::numbers::pi / std::sqrt(h.cov(2, 2));
    h.cov.row(2) *= s;
    h.cov.col(2) *= s;
  }
}

Status Mhkf::predict(const Odometry& odom, std::int64_t stamp_us) {
  const bool plausible = std::isfinite(odom.dx_m) && std::isfinite(odom.dy_m) && std::isfinite(odom.dtheta_deg) &&
                         std::fabs(odom.dx_m) < 2.0 && std::fabs(odom.dy_m) < 2.0 && std::fabs(odom.dtheta_deg) <= 360.0;
  if (!plausible) {
    ++diag_.rejected_inputs;
    Status st = predictNoOdometry(stamp_us);
    st.flags |= kRejectedInput;
    return st;
  }
  Status st;
  double dt_s = 0.0;
  if (!advanceTime(stamp_us, dt_s)) {
    ++diag_.rejected_inputs;
    st.flags |= kRejectedInput;
    return st;
  }
  const double dth = odom.dtheta_deg * kRadPerDeg;
  const double d = std::hypot(odom.dx_m, odom.dy_m);
  // Noise grows with motion: sigma_xy = k_t * d, sigma_theta = k_r * |dtheta| + k_rm * d, plus a
  // random walk in time (sigma^2 proportional to dt).
  const double sxy = std::sqrt(std::pow(params_.odom_trans_sigma_per_m * d, 2) +
                               std::pow(params_.process_xy_sigma_m_per_sqrt_s, 2) * dt_s);
  const double sth = std::sqrt(
      std::pow(params_.odom_rot_sigma_per_rad * std::fabs(dth) + params_.odom_rot_sigma_per_m * d, 2) +
      std::pow(params_.process_theta_sigma_deg_per_sqrt_s * kRadPerDeg, 2) * dt_s);
  {  // the odometry frame the recent features are kept in
    const double c = std::cos(odom_pose_.z()), s = std::sin(odom_pose_.z());
    odom_pose_ += Eigen::Vector3d(c * odom.dx_m - s * odom.dy_m, s * odom.dx_m + c * odom.dy_m, dth);
    odom_pose_.z() = wrapPi(odom_pose_.z());
  }
  for (int i = 0; i < n_; ++i) {
    Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
    const double c = std::cos(h.mean.z()), s = std::sin(h.mean.z());
    // x' = x + c dx - s dy, y' = y + s dx + c dy, theta' = theta + dtheta; F = d(x', y', theta')/d(x, y, theta).
    Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
    f(0, 2) = -s * odom.dx_m - c * odom.dy_m;
    f(1, 2) = c * odom.dx_m - s * odom.dy_m;
    h.mean.x() += c * odom.dx_m - s * odom.dy_m;
    h.mean.y() += s * odom.dx_m + c * odom.dy_m;
    h.mean.z() = wrapPi(h.mean.z() + dth);
    h.cov = f * h.cov * f.transpose();
    addProcessNoise(h, dt_s, sxy, sth);
  }
  Status c = condition();
  st.flags |= c.flags;
  return st;
}

Status Mhkf::predictNoOdometry(std::int64_t stamp_us) {
  Status st;
  double dt_s = 0.0;
  if (!advanceTime(stamp_us, dt_s)) {
    ++diag_.rejected_inputs;
    st.flags |= kRejectedInput;
    return st;
  }
  const double sxy = params_.missing_odom_xy_sigma_m_per_sqrt_s * std::sqrt(dt_s);
  const double sth = params_.missing_odom_theta_sigma_deg_per_sqrt_s * kRadPerDeg * std::sqrt(dt_s);
  n_recent_ = 0;  // without odometry the recent features cannot be carried into the robot's frame
  for (int i = 0; i < n_; ++i) addProcessNoise(hyps_[static_cast<std::size_t>(i)], dt_s, sxy, sth);
  st.flags |= condition().flags;
  return st;
}

bool Mhkf::repair(Hypothesis& h) {
  // Eigen's LLT reports failure through info() (no exception): that is the "not positive definite"
  // status; the repair clamps the eigenvalues of the symmetric part to the configured floors.
  h.cov = 0.5 * (h.cov + h.cov.transpose()).eval();
  Eigen::LLT<Eigen::Matrix3d> llt(h.cov);
  if (llt.info() == Eigen::Success && h.cov(0, 0) >= params_.min_var_xy_m2 * 0.5 &&
      h.cov(1, 1) >= params_.min_var_xy_m2 * 0.5 && h.cov(2, 2) >= params_.min_var_theta_rad2 * 0.5)
    return false;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(h.cov);
  Eigen::Vector3d ev = es.eigenvalues();
  const double floor_v = std::min(params_.min_var_xy_m2, params_.min_var_theta_rad2);
  for (int k = 0; k < 3; ++k) ev(k) = std::max(ev(k), floor_v);
  h.cov = es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
  h.cov(0, 0) = std::max(h.cov(0, 0), params_.min_var_xy_m2);
  h.cov(1, 1) = std::max(h.cov(1, 1), params_.min_var_xy_m2);
  h.cov(2, 2) = std::max(h.cov(2, 2), params_.min_var_theta_rad2);
  return true;
}

Status Mhkf::condition() {
  Status st;
  for (int i = 0; i < n_;) {
    Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
    if (!finite(h) || !(h.weight >= 0.0)) {
      h = hyps_[static_cast<std::size_t>(--n_)];
      st.flags |= kDroppedHypothesis;
      ++diag_.dropped_hypotheses;
      continue;
    }
    h.mean.z() = wrapPi(h.mean.z());
    if (repair(h)) {
      st.flags |= kRepairedCovariance;
      ++diag_.repaired_covariances;
    }
    ++i;
  }
  if (n_ == 0) {
    resetUnknown();
    st.flags |= kReseeded;
    ++diag_.reseeds;
    return st;
  }
  normalise();
  mergeClose();
  verifyChallengers(st);
  protectIncumbent();
  pruneAndCap();
  return st;
}

void Mhkf::normalise() {
  double sum = 0.0;
  for (int i = 0; i < n_; ++i) sum += hyps_[static_cast<std::size_t>(i)].weight;
  if (!(sum > 1e-300) || !std::isfinite(sum)) {
    for (int i = 0; i < n_; ++i) hyps_[static_cast<std::size_t>(i)].weight = 1.0 / n_;
    return;
  }
  for (int i = 0; i < n_; ++i) hyps_[static_cast<std::size_t>(i)].weight /= sum;
}

void Mhkf::mergeClose() {
  // Moment matching (Gaussian-sum reduction, as rUNSWift's MMCMKF): w = wi + wj,
  // mu = (wi mu_i + wj mu_j) / w, P = sum_k wk (P_k + d_k d_k^T) / w with d_k = mu_k - mu (heading wrapped).
  for (int i = 0; i < n_; ++i) {
    for (int j = i + 1; j < n_;) {
      Hypothesis& a = hyps_[static_cast<std::size_t>(i)];
      Hypothesis& b = hyps_[static_cast<std::size_t>(j)];
      Eigen::Vector3d d = b.mean - a.mean;
      d.z() = wrapPi(d.z());
      const Eigen::Matrix3d s = a.cov + b.cov;
      const double d2 = d.dot(s.inverse() * d);
      if (!(d2 < params_.merge_chi2)) {
        ++j;
        continue;
      }
      const double w = a.weight + b.weight;
      const double fa = w > 0.0 ? a.weight / w : 0.5, fb = 1.0 - fa;
      const Eigen::Vector3d mu = a.mean + fb * d;
      const Eigen::Vector3d da = -fb * d, db = fa * d;
      const Eigen::Matrix3d p = fa * (a.cov + da * da.transpose()) + fb * (b.cov + db * db.transpose());
      // The heavier one names the result; a challenger that meets a verified hypothesis is no
      // challenger any more (it found the same pose), two challengers stay one.
      const Hypothesis& heavy = a.weight >= b.weight ? a : b;
      Hypothesis merged = heavy;
      merged.weight = w;
      merged.mean = mu;
      merged.cov = p;
      merged.mean.z() = wrapPi(mu.z());
      merged.tentative = a.tentative && b.tentative;
      a = merged;
      hyps_[static_cast<std::size_t>(j)] = hyps_[static_cast<std::size_t>(--n_)];
      ++diag_.merges;
    }
  }
}

void Mhkf::pruneAndCap() {
  normalise();
  // The output (the verified incumbent) is never pruned: while challengers are verified it keeps
  // its floor weight; otherwise it is the heaviest anyway.
  const std::uint32_t best_id = best().id;
  for (int i = 0; i < n_ && n_ > 1;) {
    const Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
    if (h.weight < params_.prune_weight && h.id != best_id)
      hyps_[static_cast<std::size_t>(i)] = hyps_[static_cast<std::size_t>(--n_)];
    else
      ++i;
  }
  while (n_ > params_.max_hypotheses) {
    int lightest = -1;
    for (int i = 0; i < n_; ++i) {
      const Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
      if (h.id != best_id && (lightest < 0 || h.weight < hyps_[static_cast<std::size_t>(lightest)].weight)) lightest = i;
    }
    hyps_[static_cast<std::size_t>(lightest)] = hyps_[static_cast<std::size_t>(--n_)];
  }
  normalise();
}

double Mhkf::centreHeadingDeg(const Eigen::Vector3d& s, double camera_yaw_deg) const {
  return params_.surround.centreHeadingDeg(s.x(), s.y(), s.z() + camera_yaw_deg * kRadPerDeg);
}

Eigen::RowVector3d Mhkf::centreHeadingJacobian(const Eigen::Vector3d& s, double camera_yaw_deg) const {
  // Forward differences: exact enough for a smooth outline, and valid for a per-bearing table too.
  constexpr double kEpsXy = 1e-3, kEpsTh = 1e-4;
  const double c0 = centreHeadingDeg(s, camera_yaw_deg);
  Eigen::RowVector3d j;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d t = s;
    const double eps = k < 2 ? kEpsXy : kEpsTh;
    t(k) += eps;
    j(k) = wrap180(centreHeadingDeg(t, camera_yaw_deg) - c0) / eps;
  }
  return j;
}

}  // namespace natlm::mhkf
