// Mhkf: updates from heading likelihoods over the centre-heading. This is what breaks the field's
// point symmetry: the mirrored twin (-x, -y, theta + 180) of a pose predicts a centre-heading about
// 180 degrees away, so the likelihood weighs the two very differently.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "natlm/core/angles.hpp"
#include "natlm/interfaces/camera.hpp"
#include "natlm/mhkf/heading_model.hpp"
#include "natlm/mhkf/mhkf.hpp"

namespace natlm::mhkf {

double smoothedDensity(const HeadingLikelihood& h, double centre_deg, double sigma_deg) {
  const int n = h.bins();
  if (n == 0) return 1.0 / 360.0;
  const double bin = h.binWidthDeg();
  const double f = wrap360(centre_deg) / bin;
  const int kc = static_cast<int>(std::lround(f));
  const double a = static_cast<double>(kc) - f;  // offset of bin kc from the centre, in bins
  const int w = std::min(n / 2, static_cast<int>(std::ceil(4.0 * sigma_deg / bin)) + 1);
  const double inv2s2 = 1.0 / (2.0 * sigma_deg * sigma_deg);
  double num = 0.0, den = 0.0;
  for (int j = -w; j <= w; ++j) {
    const double dd = (a + j) * bin;
    const double g = std::exp(-dd * dd * inv2s2);
    num += static_cast<double>(h.p[static_cast<std::size_t>(wrapIndex(kc + j, n))]) * g;
    den += g;
  }
  return den > 0.0 ? num / (den * bin) : 1.0 / 360.0;
}

double headingMultiplier(double density_per_deg, double uniform_mix, double max_mult) {
  const double eps = std::clamp(uniform_mix, 0.0, 1.0);
  return std::min(eps + (1.0 - eps) * 360.0 * density_per_deg, max_mult);
}

int fallbackModes(const HeadingLikelihood& h, double spread_deg, HeadingMode& out) {
  const int n = h.bins();
  if (n == 0) return 0;
  int arg = 0;
  for (int k = 1; k < n; ++k)
    if (h.p[static_cast<std::size_t>(k)] > h.p[static_cast<std::size_t>(arg)]) arg = k;
  const int w = std::max(1, static_cast<int>(std::lround(spread_deg / h.binWidthDeg())));
  double mass = 0.0;
  for (int j = -w; j <= w; ++j) mass += h.p[static_cast<std::size_t>(wrapIndex(arg + j, n))];
  out = HeadingMode{static_cast<float>(arg * h.binWidthDeg()), static_cast<float>(mass), static_cast<float>(spread_deg)};
  return 1;
}

Status Mhkf::updateHeading(const HeadingLikelihood& h) {
  Status st;
  if (!params_.use_heading) return st;
  const int n = h.bins();
  bool ok = n >= 4 && n <= 3600 && std::isfinite(h.confidence) && validHeadYaw(h.camera_yaw_deg) &&
            h.n_modes >= 0 && h.n_modes <= HeadingLikelihood::kMaxModes;
  double sum = 0.0;
  for (int k = 0; ok && k < n; ++k) {
    const float v = h.p[static_cast<std::size_t>(k)];
    ok = std::isfinite(v) && v >= 0.0f;
    sum += v;
  }
  for (int m = 0; ok && m < h.n_modes; ++m) {
    const HeadingMode& md = h.modes[static_cast<std::size_t>(m)];
    ok = std::isfinite(md.centre_heading_deg) && std::isfinite(md.mass) && std::isfinite(md.spread_deg);
  }
  if (!ok || !(std::fabs(sum - 1.0) < 0.05)) {
    st.flags |= kRejectedInput;
    ++diag_.rejected_inputs;
    return st;
  }
  if (have_time_ && std::fabs(static_cast<double>(now_us_ - h.stamp_us)) > params_.heading_max_age_s * 1e6) {
    st.flags |= kStaleHeading;
    ++diag_.stale_headings;
    return st;
  }
  const double conf = std::clamp(static_cast<double>(h.confidence), 0.0, 1.0);
  // Modes for seeding and for the EKF step (from the producer, else the arg-max).
  n_seed_modes_ = 0;
  if (h.n_modes > 0) {
    for (int m = 0; m < h.n_modes; ++m)
      if (h.modes[static_cast<std::size_t>(m)].mass >= params_.heading_seed_min_mass)
        seed_modes_[static_cast<std::size_t>(n_seed_modes_++)] = h.modes[static_cast<std::size_t>(m)];
  } else {
    HeadingMode md;
    if (fallbackModes(h, 3.0 * params_.heading_min_spread_deg, md) && md.mass >= params_.heading_seed_min_mass)
      seed_modes_[static_cast<std::size_t>(n_seed_modes_++)] = md;
  }
  if (conf < params_.heading_ekf_min_confidence) n_seed_modes_ = 0;
  seed_modes_stamp_us_ = h.stamp_us;
  const double yaw = h.camera_yaw_deg;  // (the camera looks this far left of the body's theta)
  seed_camera_yaw_deg_ = yaw;
  const HeadingMode* top = n_seed_modes_ > 0 ? &seed_modes_[0] : nullptr;
  const bool unimodal = top && conf >= params_.heading_ekf_min_confidence && top->mass >= params_.heading_ekf_min_mass &&
                        (n_seed_modes_ < 2 || seed_modes_[1].mass < 0.5f * top->mass);
  const double model_var = params_.heading_model_sigma_deg * params_.heading_model_sigma_deg;
  auto multiplier = [&](const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, double& c,
                        Eigen::RowVector3d& j) {
    c = centreHeadingDeg(mean, yaw);
    j = centreHeadingJacobian(mean, yaw);
    const double var_c = (j * cov * j.transpose())(0, 0) + model_var;
    // w *= p(centre_heading_pred), smoothed by the hypothesis' own uncertainty.
    return headingMultiplier(smoothedDensity(h, c, std::sqrt(var_c)), params_.heading_uniform_mix,
                             params_.heading_max_multiplier);
  };
  // The sequential tests (mhkf_symmetry.cpp) compare the output with its mirrored twin, which the
  // set need not hold: its multiplier from the output's state before this update.
  const int inc = needs_seed_ ? -1 : incumbentIndex();
  double m_inc = 1.0, m_twin = 1.0;
  if (inc >= 0) {
    const Hypothesis& b = hyps_[static_cast<std::size_t>(inc)];
    const Eigen::Vector3d twin(-b.mean.x(), -b.mean.y(), b.mean.z() + std::numbers::pi);
    Eigen::Matrix3d twin_cov = b.cov;
    twin_cov(0, 2) = twin_cov(2, 0) = -b.cov(0, 2);
    twin_cov(1, 2) = twin_cov(2, 1) = -b.cov(1, 2);
    double c = 0.0;
    Eigen::RowVector3d j;
    m_twin = multiplier(twin, twin_cov, c, j);
  }
  const double evidence =
      evidenceWeight(last_heading_us_);  // this frame's share of evidence (mhkf_symmetry.cpp)
  // Every hypothesis' prediction and multiplier first (the challengers' evidence is relative to the
  // incumbent's), then the weights and the EKF steps.
  std::array<double, kCapacity> pred{}, mult{};
  std::array<Eigen::RowVector3d, kCapacity> jac{};
  for (int i = 0; i < n_; ++i) {
    const auto u = static_cast<std::size_t>(i);
    mult[u] = multiplier(hyps_[u].mean, hyps_[u].cov, pred[u], jac[u]);
  }
  if (inc >= 0) m_inc = mult[static_cast<std::size_t>(inc)];
  for (int i = 0; i < n_; ++i) {
    const auto u = static_cast<std::size_t>(i);
    Hypothesis& hy = hyps_[u];
    const double m = mult[u], c = pred[u];
    const Eigen::RowVector3d& j = jac[u];
    hy.weight *= m;
    // A challenger's heading evidence against uniform and against the incumbent (verification).
    if (hy.tentative) {
      hy.heading_ll += evidence * std::log(m);
      hy.rel_heading_ll += evidence * (std::log(m) - std::log(m_inc));
    }
    if (!unimodal) continue;
    // EKF step on a confident, unimodal likelihood: z = mode, h(s) = centre-heading(s), H = dh/ds.
    const double nu = wrap180(static_cast<double>(top->centre_heading_deg) - c);
    if (std::fabs(nu) > params_.heading_ekf_gate_deg) continue;
    const double spread = std::max(static_cast<double>(top->spread_deg), params_.heading_min_spread_deg);
    const double rz = spread * spread + model_var;
    const double s = (j * hy.cov * j.transpose())(0, 0) + rz;
    const Eigen::Vector3d k = hy.cov * j.transpose() / s;
    hy.mean += k * nu;
    const Eigen::Matrix3d ikh = Eigen::Matrix3d::Identity() - k * j;
    hy.cov = ikh * hy.cov * ikh.transpose() + rz * k * k.transpose();
    ++diag_.heading_ekf_updates;
  }
  normalise();
  testHeading(inc, m_inc, m_twin, evidence, st);
  st.flags |= condition().flags;
  return st;
}

}  // namespace natlm::mhkf
