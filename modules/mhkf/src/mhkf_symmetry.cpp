// Mhkf: noticing that the output is contradicted, by sequential tests rather than counts or running
// shares. Each test accumulates a log-likelihood ratio over the observations and restarts at zero
// whenever the evidence favours the output (Page's CUSUM), so a contradiction that lasts is noticed
// after as much evidence as the threshold asks for, whatever the frame rate, however many frames
// were uninformative in between, and however many features happen to fit by accident:
//
//   - twin (heading): log m(twin) - log m(output), m the heading multiplier of mhkf_heading.cpp and the
//     twin (-x, -y, theta + 180) the one pose the symmetric features cannot tell from the output;
//     crossing twin_llr_nats puts the twin into the set as heavy as the evidence says, and the weights
//     decide from there (the old output stays as its twin);
//   - heading contradiction: -log m(output), the likelihood ratio of "somewhere else" (a uniform
//     centre-heading, multiplier 1) against the output; crossing heading_llr_nats re-seeds;
//   - feature contradiction: log u - log l(output) per feature, u the uniform density of a feature
//     nothing explains; crossing feature_llr_nats re-seeds.
//
// A re-seed adds challengers seeded from the recent features (since the test's change point, carried
// into the robot's frame by odometry) and the fresh heading modes; mhkf_verify.cpp verifies them.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "natlm/core/angles.hpp"
#include "natlm/mhkf/feature_model.hpp"
#include "natlm/mhkf/mhkf.hpp"

namespace natlm::mhkf {

namespace {
double wrapPi(double a) { return wrap180(a * kDegPerRad) * kRadPerDeg; }

Eigen::Vector3d mirrored(const Eigen::Vector3d& s) {
  return {-s.x(), -s.y(), wrapPi(s.z() + std::numbers::pi)};
}

// D P D with D = diag(-1, -1, 1): the covariance of the mirrored pose.
Eigen::Matrix3d mirroredCov(const Eigen::Matrix3d& p) {
  Eigen::Matrix3d m = p;
  m(0, 2) = -m(0, 2);
  m(2, 0) = -m(2, 0);
  m(1, 2) = -m(1, 2);
  m(2, 1) = -m(2, 1);
  return m;
}
}  // namespace

double Mhkf::evidenceWeight(std::int64_t& last_us) const {
  // Frames of the same view a few tens of milliseconds apart are not independent looks: within
  // independent_s they share one observation's evidence.
  double k = 1.0;
  if (last_us >= 0 && params_.independent_s > 0.0)
    k = std::clamp(static_cast<double>(now_us_ - last_us) * 1e-6 / params_.independent_s, 0.0, 1.0);
  last_us = now_us_;
  return k;
}

int Mhkf::twinIndex(int of) const {
  const Hypothesis& b = hyps_[static_cast<std::size_t>(of)];
  const Eigen::Vector3d t = mirrored(b.mean);
  const Eigen::Matrix3d tc = mirroredCov(b.cov);
  for (int i = 0; i < n_; ++i) {
    if (i == of) continue;
    const Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
    Eigen::Vector3d d = h.mean - t;
    d.z() = wrapPi(d.z());
    if (d.dot((h.cov + tc).inverse() * d) < params_.feature_gate_chi2) return i;
  }
  return -1;
}

void Mhkf::testHeading(int inc, double m_inc, double m_twin, double k, Status& st) {
  if (needs_seed_ || inc < 0 || !(k > 0.0)) return;
  const Hypothesis& b = hyps_[static_cast<std::size_t>(inc)];
  if (b.id != tested_id_) {
    clearTests();
    tested_id_ = b.id;
  }
  const double off = -std::log(m_inc) * k;
  if (off > 0.0) st.flags |= kHeadingDisagrees;
  if (heading_off_llr_ <= 0.0 && off > 0.0) heading_off_since_us_ = now_us_;
  heading_off_llr_ = std::max(0.0, heading_off_llr_ + off);
  weighContradiction(Origin::kReseedHeading, off, params_.heading_llr_nats);
  // While the twin is in the set, verified and at least as heavy as the test's floor
  // (exp(-twin_llr_nats) of the output), the weights compare the two themselves. (A challenger
  // there, from a re-seed, is taken over when the test is crossed.)
  const int t = twinIndex(inc);
  if (t >= 0 && !hyps_[static_cast<std::size_t>(t)].tentative &&
      hyps_[static_cast<std::size_t>(t)].weight >= std::exp(-params_.twin_llr_nats) * b.weight) {
    twin_llr_ = 0.0;
  } else {
    twin_llr_ = std::max(0.0, twin_llr_ + k * (std::log(m_twin) - std::log(m_inc)));
    if (twin_llr_ >= params_.twin_llr_nats) {
      addTwin(inc, t, twin_llr_, st);
      return;
    }
  }
  if (heading_off_llr_ >= params_.heading_llr_nats && !haveChallengers())
    requestReseed(Origin::kReseedHeading, heading_off_llr_, st);
}

void Mhkf::testFeatures(double batch_llr) {
  // One frame's features are one look (their log-likelihood ratios summed, at most one unexplained
  // feature's ln(1 / p), p the outlier share in use): a burst of false features next to real ones that fit is
  // no contradiction, whatever their order, and one frame of clutter (false detections come together) counts
  // no more than one false feature.
  if (needs_seed_) return;
  batch_llr = std::min(batch_llr, -std::log(std::max({params_.feature_outlier_prob, outlier_share_, 1e-6})));
  weighContradiction(Origin::kReseedFeatures, batch_llr, params_.feature_llr_nats);
  if (feature_off_llr_ <= 0.0 && batch_llr > 0.0) feature_off_since_us_ = now_us_;
  feature_off_llr_ = std::max(0.0, feature_off_llr_ + batch_llr);
}

void Mhkf::weighContradiction(Origin channel, double llr, double threshold) {
  // The other boundary of the sequential test: after a re-seed the same evidence goes on being
  // summed, and when it says as clearly as it said "contradicted" that the output is right after
  // all (clutter, a burst of false features, a stretch of wrong likelihoods), the contradiction is
  // withdrawn and its challengers with it: they could otherwise be verified by chance fits.
  if (contradiction_ != channel) return;
  contradiction_llr_ += llr;
  if (contradiction_llr_ > -threshold) return;
  for (int i = 0; i < n_;) {
    const Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
    if (h.tentative && h.origin == channel) {
      hyps_[static_cast<std::size_t>(i)] = hyps_[static_cast<std::size_t>(--n_)];
      ++diag_.rejected_challengers;
      continue;
    }
    ++i;
  }
  contradiction_ = Origin::kStart;
  normalise();
}

void Mhkf::addTwin(int inc, int existing, double llr, Status& st) {
  // The twin enters as heavy as the evidence makes it: exp(llr - twin_llr_nats) times the output,
  // i.e. it outweighs the output from the moment the test is crossed. It is the mirror image of a
  // verified pose, so it explains the features exactly as well: nothing else to verify.
  const Hypothesis b = hyps_[static_cast<std::size_t>(inc)];
  int j = existing;
  if (j < 0) {
    if (n_ >= kCapacity) return;
    j = n_++;
    Hypothesis& t = hyps_[static_cast<std::size_t>(j)];
    t = Hypothesis{};
    t.mean = mirrored(b.mean);
    t.cov = mirroredCov(b.cov);
    t.id = next_id_++;
  }
  Hypothesis& t = hyps_[static_cast<std::size_t>(j)];
  t.weight = std::max(t.weight, b.weight * std::exp(llr - params_.twin_llr_nats));
  t.tentative = false;
  t.origin = Origin::kTwinHeading;
  t.origin_nats = llr;
  t.born_us = now_us_;
  twin_llr_ = 0.0;
  normalise();
  st.flags |= kChallenged;
  ++diag_.twin_challenges;
}

void Mhkf::requestReseed(Origin why, double nats, Status& st) {
  // The output is contradicted: re-seed challengers at once from the features seen since the
  // contradiction began (change point) and the fresh heading modes, or at the next features.
  if (needs_seed_) return;
  const bool by_heading = why == Origin::kReseedHeading;
  ++(by_heading ? diag_.heading_reseeds : diag_.feature_reseeds);
  seed_since_us_ = by_heading ? heading_off_since_us_ : feature_off_since_us_;
  seed_origin_ = why;
  seed_nats_ = nats;
  (by_heading ? heading_off_llr_ : feature_off_llr_) = 0.0;  // (the twin's test goes on)
  contradiction_ = why;
  contradiction_llr_ = 0.0;
  st.flags |= kReseeded;
  needs_seed_ = true;
  keep_on_seed_ = true;
  if (seedFromRecent(st)) return;
}

void Mhkf::rememberFeatures(std::span<const FieldFeature> features) {
  for (const FieldFeature& f : features) {
    RecentFeature& r = recent_[static_cast<std::size_t>(recent_head_)];
    r.f = f;
    r.t_us = now_us_;
    r.odom = odom_pose_;
    recent_head_ = (recent_head_ + 1) % kRecentFeatures;
    n_recent_ = std::min(n_recent_ + 1, kRecentFeatures);
  }
}

int Mhkf::recentFeatures(std::int64_t since_us, std::array<FieldFeature, kRecentFeatures>& out) const {
  // Each remembered feature, seen from odometry pose o_f, carried into the robot's frame now (o_now):
  // p = R(-th_now) (o_f + R(th_f) (r cos b, r sin b) - o_now). Its sigmas grow with the odometry
  // between the two (the same per-metre and per-radian noise as the prediction).
  const std::int64_t oldest =
      std::max(since_us, now_us_ - static_cast<std::int64_t>(params_.feature_memory_s * 1e6));
  int n = 0;
  for (int i = 0; i < n_recent_; ++i) {
    const int idx = ((recent_head_ - 1 - i) % kRecentFeatures + kRecentFeatures) % kRecentFeatures;
    const RecentFeature& r = recent_[static_cast<std::size_t>(idx)];
    if (r.t_us < oldest) continue;
    const double b = r.f.bearing_deg * kRadPerDeg + r.odom.z();
    const Eigen::Vector2d p_odom = r.odom.head<2>() + r.f.range_m * Eigen::Vector2d(std::cos(b), std::sin(b));
    const Eigen::Vector2d d = p_odom - odom_pose_.head<2>();
    const double c = std::cos(odom_pose_.z()), s = std::sin(odom_pose_.z());
    const Eigen::Vector2d p(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    const double range = p.norm();
    if (!(range > 0.05 && range <= params_.feature_max_range_m)) continue;
    const double moved = (odom_pose_.head<2>() - r.odom.head<2>()).norm();
    const double turned = std::fabs(wrapPi(odom_pose_.z() - r.odom.z()));
    const double th_sigma = params_.odom_rot_sigma_per_rad * turned + params_.odom_rot_sigma_per_m * moved;
    FieldFeature f = r.f;
    f.range_m = range;
    f.bearing_deg = std::atan2(p.y(), p.x()) * kDegPerRad;
    f.range_sigma_m = std::hypot(r.f.range_sigma_m, params_.odom_trans_sigma_per_m * moved);
    f.bearing_sigma_deg = std::hypot(r.f.bearing_sigma_deg, th_sigma * kDegPerRad);
    out[static_cast<std::size_t>(n++)] = f;
  }
  return n;
}

}  // namespace natlm::mhkf
