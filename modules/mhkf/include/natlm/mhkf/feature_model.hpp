#pragma once
// The range-bearing measurement model of one field feature against the known landmarks of its kind:
// prediction, Jacobian, association by Mahalanobis likelihood, and the EKF step (Joseph form).
#include <Eigen/Core>

#include "natlm/mhkf/field_model.hpp"
#include "natlm/mhkf/params.hpp"

namespace natlm::mhkf {

inline constexpr std::size_t kMaxFeaturesPerUpdate = 32;

/// One candidate association: landmark index, innovation, its covariance and Kalman quantities.
struct Association {
  bool valid = false;
  int landmark = -1;
  double d2 = 0.0;          ///< Mahalanobis^2 of the innovation
  double likelihood = 0.0;  ///< N(nu; 0, S), density per (m * rad)
  Eigen::Vector2d nu = Eigen::Vector2d::Zero();  ///< (range_m, bearing_rad) innovation
  Eigen::Matrix<double, 2, 3> h = Eigen::Matrix<double, 2, 3>::Zero();
  Eigen::Matrix2d s = Eigen::Matrix2d::Identity();
};

class FeatureModel {
 public:
  FeatureModel(const MhkfParams& params, const FieldFeature& f);
  /// Best and second-best association (by likelihood) of the feature for state (mean, cov).
  void associate(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, Association& best,
                 Association& second) const;
  /// Evaluates one landmark; false when the landmark coincides with the robot.
  bool evaluate(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, int landmark, Association& a) const;
  /// EKF step: K = P H^T S^-1, mu += K nu, P = (I - K H) P (I - K H)^T + K R K^T.
  void apply(Eigen::Vector3d& mean, Eigen::Matrix3d& cov, const Association& a) const;
  /// Uniform density of a false feature over (range, bearing): 1 / (max_range * 2 pi).
  [[nodiscard]] double outlierDensity() const;
  [[nodiscard]] const Eigen::Matrix2d& r() const { return r_; }

 private:
  const MhkfParams& params_;
  FieldFeature f_;
  Eigen::Matrix2d r_;
};

}  // namespace natlm::mhkf
