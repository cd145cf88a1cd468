#pragma once
// One robot of the demo match, run in its own process (`natlm demo robot ...`, started by the
// parent). It recomputes the same deterministic match (same world, parameters and seed; the world
// needs no IPC), takes its own robot's rows and runs, per camera frame (30 Hz):
//
//   PerceptionModule --natlm/camera--> heading plugin --natlm/heading--> FilterModule --natlm/pose-->
//                                                  \______________________________________/
//                                                            team_summary plugin --natlm/team/summary-->
//
// on a runtime::HybridBus: in-process delivery plus this robot's own Fast DDS participant (domain
// base + robot, loopback only: config/dds/local.xml) and the team participant (domain base,
// unicast 127.0.0.1: config/dds/team.xml). The parent and the teammates receive over DDS.
//
// Standard output, one line each (parsed by the parent, match_runner.hpp):
//   survey <robot> <sent> <bytes> <max_payload> <received> <rejected> <views_sent> <teammates_complete>
//          <views_used> <pairs> <sightings> <landmarks> <landmark_median_error_m> <landmark_errors>
//          <ring_coverage> <ring_median_error_m> <map_crc> <digests> <wall_s> <reject reasons>
//          (survey.hpp; printed before the match starts)
//   ready <robot> <pose readers matched> <team endpoints matched>
//   sec <s> <robot> <pos_err_m> <heading_err_deg> <hypotheses> <confidence> <team_sent>
//   end <robot> <frames> <heading_updates> <team_sent> <team_bytes> <team_max_payload> <team_received> <poses>
// Files in out_dir: poses_r<robot>.jsonl (dataset-format.md "Pose estimates") and, for the heat map
// robot, heading_r<robot>.f32 (int32 bins, then per likelihood: t_s, true centre-heading, bins floats).
#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>

#include "natlm/dds/dds_bus.hpp"

namespace natlm::demo {

inline constexpr std::int64_t kStampOffsetUs = 1'000'000;  ///< stamps must be positive: t = 0 s is 1 s

struct RobotOptions {
  int robot = 1, robots = 3;
  double seconds = 60.0;
  std::uint64_t seed = 1;
  std::string world_file;    ///< the world the parent saved (and simulated the dataset from)
  std::string sim_params;    ///< config/sim/sim.yml
  std::string demo_config;   ///< config/demo/demo.yml
  std::string ring;          ///< ring file (natlm ring build)
  std::string out_dir;       ///< where poses_r<robot>.jsonl goes
  bool use_heading = true;   ///< false: the filter ignores heading likelihoods (the symmetric baseline)
  double speed = 0.0;        ///< simulated seconds per wall second; <= 0: as fast as it goes
  int domain_base = 0;       ///< team domain; this robot's own domain is base + robot
};

/// Runs the robot until the match ends or `stop` is set; writes the protocol lines to `lines`.
/// Returns 0, or throws (ConfigError, InputError, std::runtime_error) naming what failed.
int runRobot(const RobotOptions& options, const std::atomic<bool>& stop, std::ostream& lines);

/// QoS of natlm/pose between a robot and the parent: reliable (config/dds/local.xml's
/// natlm_reliable_*), so the parent's per-robot pose counts are exact.
dds::TopicQos poseQos();

/// The domain ids a run uses for `robots` robots: base (team) .. base + robots. Derived from `pid`
/// so parallel runs do not meet; always within 0..232.
int domainBaseFor(long pid);

}  // namespace natlm::demo
