// Mhkf: seeding hypotheses from what the robot sees (after start-up, a kidnap or a long disagreement)
// instead of a blind spread over the field: poses from pairs of features (a two-landmark fix), or
// from one feature plus the heading likelihood's modes, or one feature on a 45-degree heading grid.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "natlm/core/angles.hpp"
#include "natlm/mhkf/feature_model.hpp"
#include "natlm/mhkf/heading_model.hpp"
#include "natlm/mhkf/mhkf.hpp"

namespace natlm::mhkf {

namespace {

struct Candidate {
  double log_score = -1e300;
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  double sigma_xy_m = 0.0, sigma_theta_rad = 0.0;
};

/// Keeps the best `cap` candidates by score, in a fixed array (no allocation).
class TopK {
 public:
  explicit TopK(int cap) : cap_(std::min(cap, Mhkf::kCapacity)) {}
  void offer(const Candidate& c) {
    // Near-duplicates (the same pose from another landmark pair) keep the better one only.
    for (int i = 0; i < n_; ++i) {
      Candidate& o = c_[static_cast<std::size_t>(i)];
      if ((o.s.head<2>() - c.s.head<2>()).norm() < 0.3 && angularDistance(o.s.z() * kDegPerRad, c.s.z() * kDegPerRad) < 10.0) {
        if (c.log_score > o.log_score) o = c;
        return;
      }
    }
    if (n_ < cap_) {
      c_[static_cast<std::size_t>(n_++)] = c;
      return;
    }
    int worst = 0;
    for (int i = 1; i < n_; ++i)
      if (c_[static_cast<std::size_t>(i)].log_score < c_[static_cast<std::size_t>(worst)].log_score) worst = i;
    if (c.log_score > c_[static_cast<std::size_t>(worst)].log_score) c_[static_cast<std::size_t>(worst)] = c;
  }
  [[nodiscard]] int size() const { return n_; }
  [[nodiscard]] const Candidate& operator[](int i) const { return c_[static_cast<std::size_t>(i)]; }

 private:
  std::array<Candidate, Mhkf::kCapacity> c_{};
  int n_ = 0;
  int cap_;
};

Eigen::Vector2d observedPoint(const FieldFeature& f) {
  const double b = f.bearing_deg * kRadPerDeg;
  return {f.range_m * std::cos(b), f.range_m * std::sin(b)};
}

}  // namespace

double Mhkf::seedScore(const Eigen::Vector3d& s, std::span<const FieldFeature> features) const {
  // log prod_f [(1 - p_out) max_j N(nu_fj; 0, S_fj) + p_out u] at the seed covariance, plus the
  // heading likelihood's modes (a Gaussian mixture) when they are fresh.
  const Eigen::Matrix3d p0 = Eigen::Vector3d(std::pow(params_.seed_sigma_xy_m, 2), std::pow(params_.seed_sigma_xy_m, 2),
                                             std::pow(params_.seed_sigma_theta_deg * kRadPerDeg, 2))
                                 .asDiagonal();
  double log_score = 0.0;
  const double p_out = params_.feature_outlier_prob;
  for (const FieldFeature& f : features) {
    const FeatureModel model(params_, f);
    Association a1, a2;
    model.associate(s, p0, a1, a2);
    const double l = a1.valid ? a1.likelihood : 0.0;
    log_score += std::log((1.0 - p_out) * l + p_out * model.outlierDensity());
  }
  if (params_.use_heading && n_seed_modes_ > 0) {
    const double c = centreHeadingDeg(s, seed_camera_yaw_deg_);
    double dens = 0.0;
    for (int m = 0; m < n_seed_modes_; ++m) {
      const HeadingMode& md = seed_modes_[static_cast<std::size_t>(m)];
      const double sd = std::hypot(std::max(static_cast<double>(md.spread_deg), params_.heading_min_spread_deg),
                                   params_.heading_model_sigma_deg);
      const double d = wrap180(c - static_cast<double>(md.centre_heading_deg));
      dens += static_cast<double>(md.mass) * std::exp(-0.5 * d * d / (sd * sd)) / (std::sqrt(2.0 * std::numbers::pi) * sd);
    }
    log_score += std::log(headingMultiplier(dens, params_.heading_uniform_mix, 1e9));
  }
  return log_score;
}

bool Mhkf::seedFrom(std::span<const FieldFeature> features, bool challenge) {
  if (features.empty()) return false;
  const bool have_modes = params_.use_heading && n_seed_modes_ > 0 &&
                          std::fabs(static_cast<double>(now_us_ - seed_modes_stamp_us_)) <= 2.0 * params_.heading_max_age_s * 1e6;
  if (!have_modes) n_seed_modes_ = 0;
  const double hx = 0.5 * params_.field_length_m + params_.field_margin_m;
  const double hy = 0.5 * params_.field_width_m + params_.field_margin_m;
  auto inField = [&](const Eigen::Vector3d& s) { return std::fabs(s.x()) <= hx && std::fabs(s.y()) <= hy; };
  TopK top(params_.max_hypotheses);
  auto offer = [&](const Eigen::Vector3d& s, double sxy, double sth) {
    if (!inField(s) || !s.allFinite()) return;
    Candidate c{seedScore(s, features), s, sxy, sth};
    c.s.z() = wrap180(c.s.z() * kDegPerRad) * kRadPerDeg;
    top.offer(c);
  };
  // Anchor: the nearest feature (best range); partner: the next one seen at a distinct place.
  std::size_t a = 0;
  for (std::size_t i = 1; i < features.size(); ++i)
    if (features[i].range_m < features[a].range_m) a = i;
  const FieldFeature& fa = features[a];
  const Eigen::Vector2d oa = observedPoint(fa);
  std::size_t b = features.size();
  for (std::size_t i = 0; i < features.size(); ++i) {
    if (i == a || (observedPoint(features[i]) - oa).norm() < 0.8) continue;
    if (b == features.size() || features[i].range_m < features[b].range_m) b = i;
  }
  const double sxy = params_.seed_sigma_xy_m, sth = params_.seed_sigma_theta_deg * kRadPerDeg;
  const int na = params_.landmarks.count(fa.kind);
  if (b < features.size()) {
    // Two-landmark fix: the field-frame vector between the landmarks equals the rotated robot-frame
    // vector between the observed points, which gives theta; then p = L_a - R(theta) o_a.
    const FieldFeature& fb = features[b];
    const Eigen::Vector2d ob = observedPoint(fb);
    const double dob = (ob - oa).norm(), tol = 0.5 + 0.15 * std::max(fa.range_m, fb.range_m);
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < params_.landmarks.count(fb.kind); ++j) {
        const LandmarkPosition& la = params_.landmarks.at(fa.kind, i);
        const LandmarkPosition& lb = params_.landmarks.at(fb.kind, j);
        const Eigen::Vector2d dl(lb.x_m - la.x_m, lb.y_m - la.y_m);
        if (std::fabs(dl.norm() - dob) > tol) continue;
        const double th = std::atan2(dl.y(), dl.x()) - std::atan2(ob.y() - oa.y(), ob.x() - oa.x());
        const double c = std::cos(th), s = std::sin(th);
        offer({la.x_m - (c * oa.x() - s * oa.y()), la.y_m - (s * oa.x() + c * oa.y()), th}, sxy, sth);
      }
  }
  if (top.size() == 0 || n_seed_modes_ > 0) {
    // One feature plus a heading: from the likelihood's modes (fixed point so that the pose's
    // predicted centre-heading, of the camera turned by its yaw, equals the mode), or blind on a
    // 45-degree grid.
    const int n_headings = n_seed_modes_ > 0 ? n_seed_modes_ : 8;
    const double th_sigma = n_seed_modes_ > 0 ? sth : params_.seed_blind_sigma_theta_deg * kRadPerDeg;
    for (int m = 0; m < n_headings; ++m) {
      const double target_deg = n_seed_modes_ > 0 ? static_cast<double>(seed_modes_[static_cast<std::size_t>(m)].centre_heading_deg)
                                                  : 45.0 * m;
      for (int i = 0; i < na; ++i) {
        const LandmarkPosition& la = params_.landmarks.at(fa.kind, i);
        double th = (target_deg - (n_seed_modes_ > 0 ? seed_camera_yaw_deg_ : 0.0)) * kRadPerDeg;
        Eigen::Vector3d s;
        for (int it = 0; it < 4; ++it) {
          const double dir = th + fa.bearing_deg * kRadPerDeg;
          s = {la.x_m - fa.range_m * std::cos(dir), la.y_m - fa.range_m * std::sin(dir), th};
          if (n_seed_modes_ == 0) break;
          th += wrap180(target_deg - centreHeadingDeg(s, seed_camera_yaw_deg_)) * kRadPerDeg;
        }
        offer(s, std::max(sxy, fa.range_m * th_sigma * 0.5), th_sigma);
      }
    }
  }
  if (top.size() == 0) return false;
  double max_log = -1e300;
  for (int i = 0; i < top.size(); ++i) max_log = std::max(max_log, top[i].log_score);
  // After a kidnap the candidates replace everything. An automatic re-seed keeps every hypothesis
  // (together at keep_weight) and adds the candidates as challengers: they are the output only once
  // verified over several cycles of features and heading (mhkf_verify.cpp), so a burst of bad
  // observations or a seed from one sparse frame cannot carry the pose away.
  const int first = challenge ? n_ : 0;
  if (challenge)
    for (int i = 0; i < n_; ++i) hyps_[static_cast<std::size_t>(i)].weight *= params_.reseed_keep_weight;
  double sum = 0.0;
  for (int i = 0; i < top.size(); ++i) sum += std::exp(top[i].log_score - max_log);
  n_ = first;
  for (int i = 0; i < top.size() && n_ < kCapacity; ++i) {
    const Candidate& c = top[i];
    Hypothesis& h = hyps_[static_cast<std::size_t>(n_++)];
    h = Hypothesis{};
    h.weight = std::exp(c.log_score - max_log) / sum * (challenge ? 1.0 - params_.reseed_keep_weight : 1.0);
    h.mean = c.s;
    h.cov = Eigen::Vector3d(c.sigma_xy_m * c.sigma_xy_m, c.sigma_xy_m * c.sigma_xy_m, c.sigma_theta_rad * c.sigma_theta_rad)
                .asDiagonal();
    h.id = next_id_++;
    h.tentative = challenge && first > 0;
    h.origin = seed_origin_;
    h.origin_nats = seed_nats_;
    h.born_us = now_us_;
  }
  normalise();
  return true;
}

}  // namespace natlm::mhkf
