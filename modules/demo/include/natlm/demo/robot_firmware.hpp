#pragma once
// The firmware one demo robot runs: the robot config (config/demo/robot.yml, DemoParams::robot_config)
// with this robot's player number, the run's DDS domains, and the run's values set on its modules'
// configs (runtime::ModuleSpec::overrides): the match for sim_source, the ring for heading and
// mhkf, the survey's landmark map for landmarks (when the config has that module), the team budget
// left after the survey for team_summary, the simulated loss of the team participant (its seed
// from the match seed and the player, so every robot drops its own pattern).
#include <cstdint>
#include <string>
#include <string_view>

#include "natlm/demo/demo_params.hpp"
#include "natlm/runtime/host.hpp"

namespace natlm::demo {

struct RobotRunValues {
  int robot = 1, robots = 3;
  double seconds = 60.0;
  std::uint64_t seed = 1;
  std::string world_file, sim_params;  ///< absolute paths
  std::string ring;                    ///< the heading module's ring
  std::string filter_ring;             ///< the ring whose distances the filter uses ("" = none)
  std::string landmark_map;            ///< the survey's landmark map for relocalisation ("" = none)
  bool use_heading = true;
  bool pickup_signal = true;        ///< the referee's pick-up reaches the robot
  int domain_base = 0;              ///< team domain; the robot's own is base + robot
  int team_messages_per_game = -1;  ///< the team_summary budget (-1: as configured)
  /// Simulated loss on the team participant (-1: team_dds.drop_rate as configured).
  double team_drop_rate = -1.0;
  double start_s = 0.0;  ///< the match time the robot starts at (a robot that rejoins)
  /// natlm/camera also on the robot's own DDS domain (profiles natlm_frame_writer / _reader).
  bool camera_on_dds = false;
};

/// The robot config for one robot of one run. Throws ConfigError naming the file when a module the
/// demo needs (sim_source, heading, mhkf, team_summary) is not in it, or the DDS sections are missing.
runtime::HostConfig robotHostConfig(const DemoParams& p, const RobotRunValues& v);

/// The module of `config` built from plugin `plugin`; throws ConfigError naming `origin`.
runtime::ModuleSpec& moduleOf(runtime::HostConfig& config, std::string_view plugin,
                              const std::string& origin);

}  // namespace natlm::demo
