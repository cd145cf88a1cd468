#pragma once
// Sequence scoring: pose estimates of one or more robots against a dataset's sequence.csv.
// Definitions in docs/evaluate.md ("Sequence figures").
//
// Inputs : a dataset with a sequence (dataset-format.md "Sequences"), pose estimates (JSON Lines).
// Outputs: SequenceScores (per robot and overall, kidnaps and flips with their recovery times).
#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "natlm/dataset/dataset.hpp"
#include "natlm/eval/results_io.hpp"

namespace natlm::eval {

struct SequenceParams {
  double join_tolerance_s = 0.5e-3;   ///< a pose matches a sequence row within this time
  double settle_s = 3.0;              ///< the first seconds of the sequence are not "settled"
  double half_heading_deg = 90.0;     ///< correct half: |heading error| below this ...
  double half_min_abs_x_m = 0.3;      ///< ... and x on the true side when |x_true| exceeds this
  double kidnap_jump_m = 0.5;         ///< truth moved this much more than odometry says: a kidnap
  double recovered_position_m = 0.5;  ///< recovered: position error below this ...
  double recovered_heading_deg = 30.0;  ///< ... and heading error below this ...
  double recovered_hold_s = 1.0;      ///< ... on every row for this long
};

struct Kidnap {
  int robot = 0;
  double t_s = 0.0;          ///< time of the first row after the jump
  double jump_m = 0.0;       ///< distance between the truth and the odometry prediction
  bool mirrored = false;     ///< onto the prediction's mirror: (-x, -y) within kidnap_jump_m, heading + 180
                             ///< within recovered_heading_deg
  std::optional<double> recover_s;  ///< time from the kidnap to the start of the good stretch; none: never
};

/// A flip: the estimate left the correct half with no kidnap behind it (after settle_s, outside
/// every kidnap's recovery window): a slow drift into the mirror, or a wrong decision.
struct Flip {
  int robot = 0;
  double t_s = 0.0;                 ///< first row on the wrong half
  double wrong_s = 0.0;             ///< length of that stretch on the wrong half (to its last wrong row)
  std::optional<double> recover_s;  ///< from t_s to the start of the next good stretch; none: never
};

/// Figures for one robot (robot > 0) or for all robots together (robot == 0).
struct RobotScores {
  int robot = 0;
  std::size_t rows = 0;        ///< sequence rows with a full truth (x, y, heading)
  std::size_t scored = 0;      ///< of those, rows with a pose estimate
  std::size_t missing = 0;     ///< rows with truth but no estimate
  double position_median_m = 0.0, position_p95_m = 0.0;
  double heading_median_deg = 0.0, heading_p95_deg = 0.0;
  double correct_half_pct = 0.0;          ///< over all scored rows
  std::size_t settled = 0;                ///< scored rows after settle_s and outside recovery windows
  double correct_half_settled_pct = 0.0;  ///< over the settled rows
  std::size_t kidnaps = 0, recovered = 0;
  double recover_median_s = 0.0, recover_max_s = 0.0;  ///< over recovered kidnaps
  std::size_t flips = 0;
};

struct SequenceScores {
  std::vector<RobotScores> robots;  ///< ascending robot number
  RobotScores overall;
  std::vector<Kidnap> kidnaps;      ///< every robot's, in time order per robot
  std::vector<Flip> flips;          ///< every robot's, in time order per robot
  std::size_t poses_unmatched = 0;  ///< estimates that match no sequence row
};

/// True when `est` is on the correct half (docs/evaluate.md): |heading error| < 90 deg and, when
/// |x_true| > 0.3 m, sign(x_est) == sign(x_true).
bool onCorrectHalf(double x_true_m, double heading_true_deg, double x_est_m, double heading_est_deg,
                   const SequenceParams& params = {});

/// Scores `poses` against `ds.sequence`. Throws InputError if the dataset has no sequence.
SequenceScores scoreSequence(const dataset::Dataset& ds, const std::vector<PoseRecord>& poses,
                             const SequenceParams& params = {});

void printSequenceTable(std::ostream& out, const SequenceScores& scores);
void writeSequenceJson(std::ostream& out, const SequenceScores& scores, const std::string& dataset);

}  // namespace natlm::eval
