#pragma once
// runTrack: the filter over a dataset's sequence (dataset-format.md, "Sequences"), one robot at a
// time per row, writing pose estimates as JSON Lines ("Pose estimates"). Used by `natlm track`
// and by the replay test. Ground truth is read only for the summary, never to localise.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "natlm/dataset/dataset.hpp"
#include "natlm/interfaces/heading_likelihood.hpp"
#include "natlm/mhkf/mhkf.hpp"

namespace natlm::mhkf {

/// Where a row's heading likelihood comes from (vision on the row's image, or the simulation aid).
class HeadingSource {
 public:
  virtual ~HeadingSource() = default;
  /// Fills `out` for this row; false when there is none (no frame, flat truth, ...).
  virtual bool headingFor(const dataset::SequenceRow& row, std::int64_t stamp_us, HeadingLikelihood& out) = 0;
};

struct TrackSummary {
  std::size_t rows = 0, feature_updates = 0, heading_updates = 0;
  std::size_t rejected_inputs = 0, stale_headings = 0, reseeds = 0, unknown_feature_kinds = 0;
  std::size_t with_truth = 0, correct_half = 0;
  std::vector<double> position_error_m, heading_error_deg;  ///< per row with truth
};

/// Runs every robot of `ds.sequence` (in file order) and writes one line per row to `out`.
TrackSummary runTrack(const dataset::Dataset& ds, const MhkfParams& params, HeadingSource* heading, std::ostream& out);

/// {"t_s": .., "robot": .., "x": .., "y": .., "heading_deg": .., "hypotheses": .., "weight": ..}
void writePoseLine(std::ostream& out, double t_s, int robot, const Mhkf& filter);

/// Correct half (the definition made exact for a point-symmetric field): the estimate's
/// heading within 90 degrees of the truth, and its position nearer the true (x, y) than the mirrored
/// twin (-x, -y). Unlike "same sign of x" it does not flip for robots standing on the centre line.
bool onCorrectHalf(double x_est, double y_est, double heading_est_deg, double x_true, double y_true,
                   double heading_true_deg);

/// q-quantile (0..1) of `v` (sorted copy, linear interpolation); NaN for an empty vector.
double quantile(std::vector<double> v, double q);

}  // namespace natlm::mhkf
