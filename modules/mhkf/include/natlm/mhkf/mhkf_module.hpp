#pragma once
// mhkf: the firmware module of the multi-hypothesis Kalman filter (mhkf.hpp is the core). It takes
// this robot's heading likelihoods, odometry, the framework's symmetric field features, the
// referee's pick-up events and relocalisation candidates, and publishes the hypotheses once per tick.
// Inputs are buffered in their callbacks and folded in on tick in a fixed order (pick-up, odometry,
// heading, features, candidates), whatever order the modules before it published in.
#include <cstdint>

#include "natlm/interfaces/module.hpp"
#include "natlm/mhkf/mhkf.hpp"

namespace natlm::mhkf {

inline constexpr PortInfo kMhkfInputs[] = {
    port<HeadingLikelihood>("natlm/heading", 30.0,
                            "this robot's heading likelihoods (other players' are ignored)"),
    port<Odometry>("natlm/odometry", 30.0, "odometry since the previous sample (in-process)"),
    port<FieldFeatures>("natlm/features", 30.0, "symmetric field features seen this cycle (in-process)"),
    port<GameEvent>("natlm/game_event", 0.0, "picked up by the referee (in-process; optional)"),
    port<PoseHypotheses>("natlm/pose_candidates", 0.0,
                         "relocalisation candidates (the landmarks module; optional)")};
inline constexpr PortInfo kMhkfOutputs[] = {port<PoseHypotheses>(
    "natlm/pose", 30.0, "weighted pose Gaussians, the filter's best first, once per tick")};
inline constexpr ParameterInfo kMhkfParameters[] = {
    {"filter_config", "path", 0, 0, "the filter's parameters (config/mhkf.yml)"},
    {"ring", "path", 0, 0, "optional: a ring whose distances drive the centre-heading model (\"\": none)"},
    {"use_heading", "bool", 0, 1, "0 = heading likelihoods are ignored (the symmetric baseline)"},
    {"pickup_signal", "bool", 0, 1, "1 = a pick-up event re-seeds the filter at once; 0 = it must notice"}};
inline constexpr ModuleInfo kMhkfModule{"mhkf",
                                        "0.2.0",
                                        "multi-hypothesis Kalman filter over (x, y, heading)",
                                        "runtime/mhkf.yml",
                                        kMhkfInputs,
                                        kMhkfOutputs,
                                        kMhkfParameters};

class MhkfModule final : public Module {
 public:
  MhkfModule(const Config& config, const RobotIdentity& robot);
  [[nodiscard]] const ModuleInfo& info() const override { return kMhkfModule; }
  void connect(Bus& bus) override;
  void tick(Bus& bus, std::int64_t now_us) override;

  [[nodiscard]] const Mhkf& filter() const { return filter_; }

 private:
  Mhkf filter_;
  RobotIdentity robot_;
  bool pickup_signal_;
  // Inputs since the last tick (fixed size: nothing allocates after construction).
  Odometry odom_{};
  bool have_odom_ = false, picked_up_ = false, have_features_ = false, have_candidates_ = false;
  HeadingLikelihood heading_;
  bool have_heading_ = false;
  FieldFeatures features_{};
  PoseHypotheses candidates_{};
  PoseHypotheses out_{};
  std::uint32_t status_ = 0;
  std::uint64_t foreign_headings_ = 0;
};

}  // namespace natlm::mhkf
