#pragma once
// FilterModule: natlm::mhkf::MhkfModule on the bus. Heading likelihoods arrive on natlm/heading
// (only this robot's: a sample from another player is ignored); odometry and the framework's field
// features come from the match (setInputs, as a firmware's motion and vision modules would hand
// them over); every tick predicts, folds in the latest likelihood and the features (the heading
// first, as natlm track does, so a filter waiting to seed uses both) and publishes the
// hypotheses on natlm/pose. Nothing allocates after construction.
//
//   inputs:  HeadingLikelihood on natlm/heading; Odometry + FieldFeature[] via setInputs
//   outputs: PoseHypotheses on natlm/pose
#include <cstdint>
#include <span>

#include "natlm/interfaces/module.hpp"
#include "natlm/mhkf/mhkf_module.hpp"

namespace natlm::demo {

class FilterModule final : public Module {
 public:
  FilterModule(const mhkf::MhkfParams& params, std::uint8_t player, int heading_bins, bool pickup_signal);

  [[nodiscard]] const ModuleInfo& info() const override;
  void connect(Bus& bus) override;
  void tick(Bus& bus, std::int64_t now_us) override;

  /// This cycle's odometry (robot frame, since the last cycle), features and pick-up flag. The
  /// span must stay valid until tick().
  void setInputs(const mhkf::Odometry& odom, std::span<const mhkf::FieldFeature> features, bool picked_up);

  [[nodiscard]] const mhkf::Mhkf& filter() const { return module_.filter(); }
  [[nodiscard]] float lastConfidence() const { return heading_.confidence; }
  [[nodiscard]] const HeadingLikelihood& lastHeading() const { return heading_; }
  [[nodiscard]] std::uint64_t headingUpdates() const { return heading_updates_; }
  [[nodiscard]] std::uint64_t foreignHeadings() const { return foreign_headings_; }

 private:
  mhkf::MhkfModule module_;
  std::uint8_t player_;
  bool pickup_signal_;
  HeadingLikelihood heading_;
  bool heading_fresh_ = false;
  mhkf::Odometry odom_;
  std::span<const mhkf::FieldFeature> features_;
  bool picked_up_ = false;
  PoseHypotheses out_;
  std::uint64_t heading_updates_ = 0, foreign_headings_ = 0;
};

/// The filter's output (mhkf::PoseHypotheses) as the bus representation.
void toBusPose(const mhkf::PoseHypotheses& in, PoseHypotheses& out);

}  // namespace natlm::demo
