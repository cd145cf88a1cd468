#pragma once
// One robot of the demo match, run in its own process (`natlm demo robot ...`, started by the
// parent): a firmware. Before kick-off it takes part in the team's survey (survey.hpp); then it runs
// the robot config (config/demo/robot.yml: sim_source, heading, mhkf, team_summary, landmarks, loaded as
// plugins; robot_firmware.hpp sets the run's values) in a runtime::Host stepped on the simulated
// clock, one step per match row (30 Hz):
//
//   sim_source --natlm/camera, odometry, features, game_event--> heading --natlm/heading--> mhkf
//   mhkf --natlm/pose--> team_summary --natlm/team/summary--> teammates
//   natlm/camera, natlm/pose --> landmarks --natlm/bands; natlm/pose_candidates--> mhkf
//
// over its own Fast DDS participant (domain base + robot, loopback only: config/dds/local.xml; the
// parent logs natlm/pose and natlm/heading from it) and the team participant (domain base, unicast
// 127.0.0.1: config/dds/team.xml). It knows no ground truth: the parent scores what it publishes.
//
// Standard output, one line each (parsed by the parent, match_runner.hpp):
//   survey <robot> <sent> <bytes> <max_payload> <received> <rejected> <views_sent> <teammates_complete>
//          <views_used> <pairs> <sightings> <landmarks> <landmark_median_error_m> <landmark_errors>
//          <ring_coverage> <ring_median_error_m> <map_crc> <digests> <wall_s> <reject reasons>
//          (survey.hpp; printed before the match starts)
//   ready <robot> <pose readers matched> <team endpoints matched>
//   end <robot> <frames> <heading likelihoods published> <team_sent> <team_bytes> <team_max_payload>
//       <team_received> <poses published>
// Files in out_dir: survey_map.csv (the heat map robot), ring_map_r<robot>.yml (ring.distances map),
// landmark_map_r<robot>.csv (the survey's landmarks, for the landmarks module's relocalisation).
#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>

namespace natlm::demo {

inline constexpr std::int64_t kStampOffsetUs = 1'000'000;  ///< stamps must be positive: t = 0 s is 1 s

struct RobotOptions {
  int robot = 1, robots = 3;
  double seconds = 60.0;
  std::uint64_t seed = 1;
  std::string world_file;     ///< the world the parent saved (and simulated the dataset from)
  std::string sim_params;     ///< config/sim/sim.yml
  std::string demo_config;    ///< config/demo/demo.yml
  std::string ring;           ///< ring file (natlm ring build)
  std::string out_dir;        ///< where poses_r<robot>.jsonl goes
  bool use_heading = true;    ///< false: the filter ignores heading likelihoods (the symmetric baseline)
  bool pickup_signal = true;  ///< false: the referee's pick-up is withheld (the filter must notice)
  double speed = 0.0;         ///< simulated seconds per wall second; <= 0: as fast as it goes
  int domain_base = 0;        ///< team domain; this robot's own domain is base + robot
  /// Simulated loss on the team channel, 0..1 (-1: team_dds.drop_rate as configured).
  double drop_rate = -1.0;
  bool rejoin = false;         ///< restarted mid-match: takes the team's map and match time, then plays on
  bool camera_on_dds = false;  ///< natlm/camera also goes out on the robot's own domain
};

/// Runs the robot until the match ends or `stop` is set; writes the protocol lines to `lines`.
/// Returns 0, or throws (ConfigError, InputError, std::runtime_error) naming what failed.
int runRobot(const RobotOptions& options, const std::atomic<bool>& stop, std::ostream& lines);

/// The domain ids a run uses for `robots` robots: base (team) .. base + robots. Derived from `pid`
/// so parallel runs do not meet; always within 0..232.
int domainBaseFor(long pid);

}  // namespace natlm::demo
