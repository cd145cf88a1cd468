#pragma once
// Parameters of `natlm demo` (config/demo/demo.yml): how often each robot's modules run, which
// module configs they read, and the DDS profiles of a robot's participants. Every key is required.
#include <string>

namespace natlm::demo {

struct DemoParams {
  int perception_every_n = 1;   ///< heading on every N-th camera frame
  int band_margin_px = 3;       ///< rows rendered beyond the sampler's band, pixels
  bool occluders = true;        ///< teammates drawn into each other's frames
  bool ring_distances = false;  ///< build the ring with the dataset's surroundings.csv (a ring that knows distances)
  std::string heading_method = "default";
  std::string horizon_config, heading_config;  ///< absolute paths
  std::string filter_config;                   ///< absolute path (config/mhkf.yml)
  bool pickup_signal = false;   ///< pass the referee's pick-up to the filter
  std::string team_config;      ///< absolute path (config/runtime/team_summary.yml)
  int team_every_n = 3;         ///< team_summary tick every N-th frame
  std::string local_profile_file, local_participant, team_profile_file, team_participant;
  double discovery_timeout_s = 5.0;  ///< seconds
  double linger_s = 0.6;             ///< seconds
  int heatmap_robot = 1;
  double field_px_per_m = 70.0;

  /// Reads config/demo/demo.yml; relative paths are relative to the file. Throws ConfigError naming
  /// the file and the missing or out-of-range key.
  static DemoParams load(const std::string& path);
};

/// `<config_dir>/demo/demo.yml`
std::string defaultDemoConfigPath(const std::string& config_dir);

}  // namespace natlm::demo
