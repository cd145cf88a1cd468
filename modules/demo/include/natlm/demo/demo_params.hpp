#pragma once
// Parameters of `natlm demo` (config/demo/demo.yml): the firmware each robot runs (a robot config),
// the referee, where the ring's distances come from, the survey before kick-off, the plots. Every
// key is required.
#include <string>

namespace natlm::demo {

/// Where the ring's distances (the filter's centre-heading model) come from: none (the configured
/// constant room), the simulator's truth (dataset/surroundings.csv), or the team's survey map.
enum class RingSource { kNone, kTruth, kMap, kFloor };
RingSource parseRingSource(const std::string& name, const std::string& where);
const char* ringSourceName(RingSource s);

/// The survey before kick-off (survey.hpp, docs/demo.md "The survey").
struct SurveyParams {
  bool enabled = true;
  int views = 12;        ///< views per pose, view k aimed at bearing 360 k / views from the centre
  bool sideline = true;  ///< also survey from the sideline entry point (x as the start, on the touch line)
  double target_range_m = 6.0;     ///< ... at a point this far from the field centre, metres
  int max_view_offset = 1;         ///< pair views whose numbers differ by at most this
  double min_baseline_m = 0.5;     ///< ... of robots at least this far apart, metres
  double max_baseline_m = 4.0;     ///< ... and at most this far, metres
  double pose_sigma_m = 0.03;      ///< error of the start pose a robot believes, metres (1 sigma)
  double pose_sigma_deg = 0.5;     ///< ... and of its heading, degrees (1 sigma)
  double timeout_s = 5.0;          ///< wall seconds of the whole exchange (views, resends, digests)
  double resend_interval_s = 0.1;  ///< wall seconds between two rounds of digests and resends
  bool repair = true;              ///< resend what teammates' digests lack (false: every chunk once)
  int max_messages = 80;           ///< survey messages per robot per game (counted against the team budget)
  std::string landmarks_config;    ///< absolute path (config/landmarks.yml)
  std::string profile_file;        ///< absolute path (config/demo/survey_dds.xml: the survey topic's QoS)
  std::string writer_profile, reader_profile;
};

struct DemoParams {
  std::string robot_config;   ///< absolute path (config/demo/robot.yml): the firmware each robot runs
  bool pickup_signal = true;  ///< referee.pickup_signal: the referee's pick-up reaches the robots
  RingSource ring_source = RingSource::kTruth;  ///< ring.distances: none | truth | map | floor
  SurveyParams survey;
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
