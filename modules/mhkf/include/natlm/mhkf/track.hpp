#pragma once
// runTrack: the filter over a recorded sequence, one robot at a time per row, writing pose estimates
// as JSON Lines (dataset-format.md, "Pose estimates"). Used by `natlm track` and by the replay test.
// The sequence comes in as plain rows (TrackInput): reading a dataset's files is the caller's part
// (`natlm track` reads them with the dataset module), so the filter library does not depend on it.
// Ground truth is read only for the summary, never to localise.
#include <cstdint>
#include <optional>
#include <ostream>
#include <vector>

#include "natlm/interfaces/heading_likelihood.hpp"
#include "natlm/mhkf/mhkf.hpp"

namespace natlm::mhkf {

/// One row of a sequence: a robot at one time step (dataset-format.md, "Sequences").
struct TrackRow {
  double t_s = 0.0;
  int robot = 0;
  double odom_dx_m = 0.0, odom_dy_m = 0.0, odom_dtheta_deg = 0.0;  ///< since the robot's previous row
  double head_yaw_deg = 0.0;  ///< the camera's yaw against the body (kinematics), degrees
  std::optional<double> x_m, y_m, heading_deg, centre_heading_deg;  ///< ground truth (summary only)
};

/// A field feature a robot saw at t_s (the framework's vision output).
struct TrackObservation {
  double t_s = 0.0;
  int robot = 0;
  FieldFeature feature;
};

struct TrackInput {
  std::vector<TrackRow> rows;                  ///< in file order
  std::vector<TrackObservation> observations;  ///< any order (sorted by time per robot)
};

/// Where a row's heading likelihood comes from (vision on the row's image, or the simulation aid).
class HeadingSource {
 public:
  virtual ~HeadingSource() = default;
  /// Fills `out` for row number `row_index` of the input; false when there is none (no frame, ...).
  virtual bool headingFor(std::size_t row_index, const TrackRow& row, std::int64_t stamp_us,
                          HeadingLikelihood& out) = 0;
};

/// The output of a robot's filter changed to another hypothesis (what `natlm track` reports as the
/// evidence behind a recovery).
struct OutputSwitch {
  double t_s = 0.0;
  int robot = 0;
  Origin origin = Origin::kStart;  ///< where the new output came from
  double origin_nats = 0.0;        ///< the sequential test's evidence that made it, nats
  double x_m = 0.0, y_m = 0.0, heading_deg = 0.0;
};

/// The output of one row (what the row's JSON line holds).
struct PoseEstimate {
  double t_s = 0.0;
  int robot = 0;
  double x_m = 0.0, y_m = 0.0, heading_deg = 0.0;
};

struct TrackSummary {
  std::size_t rows = 0, feature_updates = 0, heading_updates = 0;
  std::size_t rejected_inputs = 0, stale_headings = 0, reseeds = 0;
  std::size_t twins = 0, heading_reseeds = 0, feature_reseeds = 0;
  std::size_t with_truth = 0, correct_half = 0;
  std::vector<double> position_error_m, heading_error_deg;  ///< per row with truth
  std::vector<OutputSwitch> switches;                       ///< every robot's, in row order
  std::vector<PoseEstimate> estimates;                      ///< one per row, in row order
};

/// Runs every robot of `in.rows` (in file order) and writes one line per row to `out`.
TrackSummary runTrack(const TrackInput& in, const MhkfParams& params, HeadingSource* heading,
                      std::ostream& out);

/// {"t_s": .., "robot": .., "x": .., "y": .., "heading_deg": .., "hypotheses": .., "weight": ..}
void writePoseLine(std::ostream& out, double t_s, int robot, const Mhkf& filter);

/// Correct half (made exact for a point-symmetric field): the estimate's
/// heading within 90 degrees of the truth, and its position nearer the true (x, y) than the mirrored
/// twin (-x, -y). Unlike "same sign of x" it does not flip for robots standing on the centre line.
bool onCorrectHalf(double x_est, double y_est, double heading_est_deg, double x_true, double y_true,
                   double heading_true_deg);

/// q-quantile (0..1) of `v` (sorted copy, linear interpolation); NaN for an empty vector.
double quantile(std::vector<double> v, double q);

}  // namespace natlm::mhkf
