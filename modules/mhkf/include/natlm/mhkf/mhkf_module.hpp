#pragma once
// MhkfModule: the thin module around the Mhkf core (inputs in, PoseHypotheses out). The host
// framework's contract (interfaces/) will replace the plain on*/tick methods.
//
//   inputs:     Odometry (robot frame, since the last), FieldFeature[] (symmetric), HeadingLikelihood,
//               PoseHypotheses as pose candidates (relocalisation on the surroundings)
//   outputs:    PoseHypotheses (per tick)
//   parameters: config/mhkf.yml (MhkfParams, loadParams)
#include <cstdint>
#include <span>

#include "natlm/interfaces/heading_likelihood.hpp"
#include "natlm/mhkf/mhkf.hpp"
#include "natlm/mhkf/pose_hypotheses.hpp"

namespace natlm {
class Config;
}

namespace natlm::mhkf {

class MhkfModule {
 public:
  MhkfModule(const Config& cfg, std::uint8_t player);
  MhkfModule(const MhkfParams& params, std::uint8_t player);

  void onOdometry(const Odometry& odom, std::int64_t stamp_us);
  /// Odometry did not arrive for this step (covariance grows by the missing-odometry noise).
  void onMissingOdometry(std::int64_t stamp_us);
  void onFeatures(std::span<const FieldFeature> features);
  void onHeading(const HeadingLikelihood& h);
  /// Candidate poses from a relocalisation on the surroundings (the landmarks module), as weighted
  /// Gaussians; a message that fails PoseHypotheses::verify() is rejected (status kRejectedInput).
  void onPoseCandidates(const PoseHypotheses& candidates);
  /// The framework's "picked up" signal.
  void onPickedUp();
  /// Fills and returns the output of this cycle (status = the bits of every input since the last tick).
  const PoseHypotheses& tick();

  [[nodiscard]] const Mhkf& filter() const { return filter_; }

 private:
  Mhkf filter_;
  PoseHypotheses out_;
  std::uint32_t status_ = 0;
};

/// Converts the filter's set (heaviest first, at most PoseHypotheses::kMax).
void toPoseHypotheses(const Mhkf& filter, PoseHypotheses& out);

}  // namespace natlm::mhkf
