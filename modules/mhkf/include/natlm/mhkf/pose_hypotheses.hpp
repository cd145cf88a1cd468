#pragma once
// PoseHypotheses: the filter's output representation (bounded: at most kMax Gaussians).
// Lives here until the interfaces/ contract takes it over.
#include <array>
#include <cstdint>

namespace natlm::mhkf {

struct PoseHypothesis {
  float weight = 0.0f;      ///< normalised, 0..1
  float x_m = 0.0f;         ///< field frame, metres
  float y_m = 0.0f;
  float theta_deg = 0.0f;   ///< heading CCW from +x, [0, 360)
  /// Upper triangle of the covariance: xx (m^2), xy (m^2), x-theta (m*deg), yy (m^2), y-theta (m*deg),
  /// theta-theta (deg^2).
  std::array<float, 6> cov{};
};

struct PoseHypotheses {
  static constexpr int kMax = 12;
  std::int64_t stamp_us = 0;  ///< time of the last input folded in, microseconds
  std::uint8_t player = 0;    ///< 1..7 (0 = unknown)
  std::uint8_t count = 0;     ///< valid entries, heaviest first
  std::uint32_t status = 0;   ///< StatusFlag bits of the last cycle (mhkf.hpp)
  std::array<PoseHypothesis, kMax> h{};

  /// Finite values, weights in [0, 1] summing to 1 (+-1e-3), count <= kMax, headings in [0, 360),
  /// variances non-negative.
  [[nodiscard]] bool verify() const;
};

}  // namespace natlm::mhkf
