#pragma once
// What `natlm demo` prints and writes after a run: the per-robot and overall table (figures from
// eval::scoreSequence, docs/evaluate.md "Sequence figures"), the side-by-side comparison of a run
// with and without heading likelihoods, and the --summary JSON.
#include <ostream>
#include <string>
#include <vector>

#include "natlm/demo/match_runner.hpp"
#include "natlm/eval/results_io.hpp"
#include "natlm/eval/sequence_scoring.hpp"

namespace natlm::demo {

struct RunReport {
  std::string name;  ///< "with heading" / "no heading"
  eval::SequenceScores scores;
  MatchRun run;
  std::vector<std::string> warnings;  ///< bad pose lines, unmatched estimates
  std::string ring_source;            ///< ring.distances: none | truth | map | floor
  bool pickup_signal = true;          ///< the referee's pick-up reached the robots
};

/// Every poses_r<R>.jsonl of `run_dir` (robots 1..robots) in one list; bad lines go to `warnings`.
std::vector<eval::PoseRecord> readRunPoses(const std::string& run_dir, int robots,
                                           std::vector<std::string>& warnings);

/// Team totals of a run.
struct TeamTotals {
  std::uint64_t messages = 0, bytes = 0, max_payload = 0, received = 0;
};
TeamTotals teamTotals(const MatchRun& run);

/// The survey of a run (survey.hpp): totals over the robots, and the map of the lowest-numbered
/// robot that reported one (every robot builds the same map from the same views: `agreed`).
struct SurveyTotals {
  int robots = 0;  ///< robots that reported a survey
  std::uint64_t messages = 0, bytes = 0, max_payload = 0, received = 0, rejected = 0;
  std::uint64_t own_chunks = 0, resent = 0, digests_sent = 0, duplicates = 0;
  std::uint64_t expected =
      0;  ///< chunks the robots would receive with nothing lost: sum over robots of its teammates' own chunks
  bool complete = false;  ///< every reporting robot holds every teammate's survey complete
  SurveyReport map;       ///< the lowest-numbered reporting robot's figures
  bool agreed = false;    ///< every reporting robot's map CRC is the same
};
SurveyTotals surveyTotals(const MatchRun& run);
void printSurvey(std::ostream& out, const MatchRun& run);

void printRunTable(std::ostream& out, const RunReport& report);
void printComparison(std::ostream& out, const RunReport& with, const RunReport& without);
/// JSON with fixed keys (correct_half_pct, median_position_error_m, median_heading_error_deg,
/// team_messages, max_team_payload_bytes, ...) for `main`, per robot, and `other` under "no_heading".
/// Written whole or not at all (AtomicFile); throws WriteError naming `path`.
void writeSummaryJson(const std::string& path, const RunReport& main, const RunReport* other, int seed,
                      double seconds);

}  // namespace natlm::demo
