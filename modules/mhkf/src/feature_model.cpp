#include "natlm/mhkf/feature_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "natlm/core/angles.hpp"

namespace natlm::mhkf {

FeatureModel::FeatureModel(const MhkfParams& params, const FieldFeature& f) : params_(params), f_(f) {
  // R = diag(sigma_r^2, sigma_b^2): the detector's stated sigmas with floors, range error growing
  // with range (a distance from the image foot point degrades with distance).
  const double sr = std::max(f.range_sigma_m, params.min_range_sigma_m) + params.range_sigma_per_m * f.range_m;
  const double sb = std::max(f.bearing_sigma_deg, params.min_bearing_sigma_deg) * kRadPerDeg;
  r_ = Eigen::Vector2d(sr * sr, sb * sb).asDiagonal();
}

double FeatureModel::outlierDensity() const {
  return 1.0 / (params_.feature_max_range_m * 2.0 * std::numbers::pi);
}

bool FeatureModel::evaluate(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, int landmark,
                            Association& a) const {
  const LandmarkPosition& l = params_.landmarks.at(f_.kind, landmark);
  // h(s) = (|L - p|, atan2(Ly - y, Lx - x) - theta).
  const double dx = l.x_m - mean.x(), dy = l.y_m - mean.y();
  const double q = dx * dx + dy * dy;
  if (q < 1e-6) return false;
  const double r = std::sqrt(q);
  const double b = std::atan2(dy, dx) - mean.z();
  a.nu.x() = f_.range_m - r;
  a.nu.y() = wrap180((f_.bearing_deg * kRadPerDeg - b) * kDegPerRad) * kRadPerDeg;
  // dh/ds: range (-dx/r, -dy/r, 0); bearing (dy/q, -dx/q, -1).
  a.h << -dx / r, -dy / r, 0.0, dy / q, -dx / q, -1.0;
  a.s = a.h * cov * a.h.transpose() + r_;
  const double det = a.s.determinant();
  if (!(det > 0.0)) return false;
  a.d2 = a.nu.dot(a.s.inverse() * a.nu);
  a.likelihood = std::exp(-0.5 * a.d2) / (2.0 * std::numbers::pi * std::sqrt(det));
  a.landmark = landmark;
  a.valid = std::isfinite(a.d2);
  return a.valid;
}

void FeatureModel::associate(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, Association& best,
                             Association& second) const {
  best.valid = second.valid = false;
  Association a;
  const int n = params_.landmarks.count(f_.kind);
  for (int j = 0; j < n; ++j) {
    if (!evaluate(mean, cov, j, a)) continue;
    if (!best.valid || a.likelihood > best.likelihood) {
      second = best;
      best = a;
    } else if (!second.valid || a.likelihood > second.likelihood) {
      second = a;
    }
  }
}

void FeatureModel::apply(Eigen::Vector3d& mean, Eigen::Matrix3d& cov, const Association& a) const {
  const Eigen::Matrix<double, 3, 2> k = cov * a.h.transpose() * a.s.inverse();
  mean += k * a.nu;
  const Eigen::Matrix3d ikh = Eigen::Matrix3d::Identity() - k * a.h;
  cov = ikh * cov * ikh.transpose() + k * r_ * k.transpose();
}

}  // namespace natlm::mhkf
