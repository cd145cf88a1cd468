#pragma once
// The parent's side of one demo run: starts one `natlm demo robot` process per robot, listens on
// each robot's natlm/pose and natlm/heading (its own DDS domain: poses_r<R>.jsonl, the heat map) and
// on the team topic, prints a live line per simulated second from the poses against the match's
// truth, and collects the children's end-of-run counters.
// Bounded: a run that overstays its deadline, or a stop request (SIGINT), ends every child.
#include <atomic>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "natlm/dataset/dataset.hpp"
#include "natlm/demo/demo_params.hpp"

namespace natlm::demo {

struct MatchRunOptions {
  int robots = 3;
  double seconds = 60.0;
  std::uint64_t seed = 1;
  std::string exe;  ///< the natlm executable (selfExecutable())
  std::string world_file, sim_params, demo_config, ring;
  std::string run_dir;  ///< poses_r<R>.jsonl, heading_r<R>.f32, robot_<R>.log
  bool use_heading = true;
  bool pickup_signal = true;  ///< false: the referee's pick-up is withheld
  double speed = 0.0;         ///< simulated seconds per wall second; <= 0: as fast as it goes
  int domain_base = 0;
  int restart_robot = 0;       ///< this robot's process is killed (SIGKILL) and started again (0: none)
  double restart_at_s = 0.0;   ///< ... once its poses reach this match time, seconds
  double drop_rate = -1.0;     ///< simulated loss on the robots' team channel (-1: as the robot config says)
  bool camera_on_dds = false;  ///< the robots also publish natlm/camera on their own domains (for recording)
  std::ostream* live = nullptr;             ///< live lines (none: quiet)
  const dataset::Dataset* truth = nullptr;  ///< the match's sequence with ground truth (live lines, heat map)
};

/// A robot's survey as its `survey` line reports it (survey.hpp, SurveyOutcome).
struct SurveyReport {
  bool present = false;
  std::uint64_t sent = 0, bytes = 0, max_payload = 0, received = 0, rejected = 0;
  int views_sent = 0, teammates_complete = 0, views_used = 0, pairs = 0, sightings = 0, landmarks = 0;
  double landmark_median_error_m = -1.0;  ///< -1: none
  int landmark_errors = 0;
  double ring_coverage = 0.0, ring_median_error_m = -1.0;
  unsigned map_crc = 0;
  int digests = 0;
  double wall_s = 0.0;
  std::uint64_t own_chunks = 0, resent = 0, digests_sent = 0, duplicates = 0;
  int rounds = 0;
  std::string reject_reasons;
};

/// Parses the fields after "survey <robot>"; false when the line is malformed.
bool parseSurveyFields(std::istream& in, SurveyReport& out);

struct RobotRun {
  int robot = 0;
  int exit_code = -1;
  bool ready = false, ended = false;
  std::uint64_t frames = 0, heading_updates = 0;  ///< rows played; heading likelihoods published
  std::uint64_t team_sent = 0, team_bytes = 0, team_max_payload = 0,
                team_received = 0;  ///< the child's counts
  std::uint64_t poses_published = 0;
  std::uint64_t poses_received = 0;       ///< natlm/pose samples the parent received over DDS
  std::uint64_t team_seen_by_parent = 0;  ///< this robot's team summaries the parent received over DDS
  bool restarted = false;                 ///< killed and started again (--restart-robot)
  double killed_at_s = -1.0;              ///< match time of its last pose before the kill
  double resumed_at_s = -1.0;             ///< match time of its first pose after the restart
  double recovered_at_s = -1.0;           ///< first pose after that within 0.5 m and 30 deg of the truth
  SurveyReport survey;
};

struct MatchRun {
  std::vector<RobotRun> robots;
  double wall_s = 0.0;
  bool interrupted = false, timed_out = false;
  [[nodiscard]] bool allExitedCleanly() const;
};

/// Runs the match's robots as child processes and waits for them (or `stop`).
MatchRun runMatch(const MatchRunOptions& options, const DemoParams& params, const std::atomic<bool>& stop);

}  // namespace natlm::demo
