#pragma once
// sim_source: one simulated robot's senses, as a firmware's vision and motion would publish them.
// It simulates the whole match at start-up (simulateMatch: deterministic for its seed, every robot
// walking, the referee's kidnaps, odometry with drift and slips, symmetric field features with
// misses and false positives), then on each tick plays this robot's next row (one row per tick: tick
// it at the match's rate, sim.yml match.rate_hz): its odometry, the features seen since the
// previous row, the referee's pick-up when it was kidnapped (if `pickup_signal`), and every
// camera_every_n rows a camera frame rendered at its true camera pose, with the kinematic horizon
// and its joint-angle error (source report, section 5), its teammates drawn in and, with the
// simulator's detector on, their boxes. Only the band of rows the horizon sampler reads is
// rendered (pixel-identical to a crop of the full frame). The frame is the renderer's buffer:
// in-process, valid during the publish. A test harness, not a firmware module: the detector's
// boxes allocate per frame.
#include <cstdint>
#include <vector>

#include "natlm/interfaces/module.hpp"
#include "natlm/sim/ground_truth.hpp"
#include "natlm/sim/match.hpp"
#include "natlm/sim/renderer.hpp"
#include "natlm/sim/sim_config.hpp"

namespace natlm::sim {

inline constexpr PortInfo kSimSourceOutputs[] = {
    port<CameraFrame>("natlm/camera", 30.0,
                      "the simulated camera frame with the kinematic horizon (in-process)"),
    port<Odometry>("natlm/odometry", 30.0, "odometry since the previous row (in-process)"),
    port<FieldFeatures>("natlm/features", 30.0,
                        "symmetric field features seen since the previous row (in-process)"),
    port<GameEvent>("natlm/game_event", 0.0,
                    "the referee's pick-up, when the robot was kidnapped (in-process)")};
inline constexpr ParameterInfo kSimSourceParameters[] = {
    {"world", "path", 0, 0, "world file (natlm sim world, or a preset saved by natlm demo)"},
    {"sim_config", "path", 0, 0, "simulator parameters (config/sim/sim.yml)"},
    {"horizon_config", "path", 0, 0, "horizon sampler parameters: the band of rows rendered"},
    {"robots", "", 1, 7, "robots in the match (this one is the robot identity's player)"},
    {"seconds", "s", 1, 3600, "match length"},
    {"seed", "", 0, 2147483647, "match seed (every robot of a match gives the same)"},
    {"band_margin_px", "px", 0, 100, "rows rendered beyond the sampler's band"},
    {"camera_every_n", "", 1, 30, "a camera frame every N rows"},
    {"occluders", "bool", 0, 1, "1 = the teammates are drawn into the frames"},
    {"pickup_signal", "bool", 0, 1, "1 = the referee's pick-up is published when the robot is kidnapped"}};
inline constexpr ModuleInfo kSimSourceModule{"sim_source",
                                             "0.2.0",
                                             "a simulated robot's camera, odometry and field features",
                                             "runtime/sim_source.yml",
                                             {},
                                             kSimSourceOutputs,
                                             kSimSourceParameters};

class SimSourceModule final : public Module {
 public:
  SimSourceModule(const Config& config, const RobotIdentity& robot);
  [[nodiscard]] const ModuleInfo& info() const override { return kSimSourceModule; }
  void connect(Bus&) override {}
  void tick(Bus& bus, std::int64_t now_us) override;

  /// Rows of this robot in the match (ticks until it is over).
  [[nodiscard]] std::size_t rows() const { return rows_.size(); }

 private:
  void publishFrame(Bus& bus, std::int64_t now_us, std::size_t row);

  SimParams params_;
  World world_;
  std::uint8_t player_;
  double band_half_px_;
  int camera_every_n_;
  bool occluders_on_, pickup_signal_;
  std::vector<SequenceRecord> rows_;              // this robot's rows
  std::vector<FieldFeatures> features_;           // per row: seen since the previous one
  std::vector<std::vector<Occluder>> teammates_;  // per row: the others, where they stand
  Renderer renderer_;
  StaticWorld truth_;  // what hides a robot from the detector
  Rng rng_, detector_rng_;
  std::size_t next_ = 0;
};

}  // namespace natlm::sim
