#pragma once
// Calibration views registered against each other before stitching. The report's calibration turns
// the robot on the centre spot by hand (4.1); the recorded headings are then off by a few degrees,
// and the stitched ring doubles or drops what lies at the seams. Neighbouring views overlap (a Nao
// sees about 56 degrees, the views are 40 degrees apart), so the overlaps say how far each pair was
// really turned: each pair's relative turn is measured by zero-mean normalised correlation of the
// overlapping columns, and the corrections of all views are the least-squares solution of these
// measurements with a prior pulling every correction towards zero (the recorded headings fix the
// ring's absolute orientation; nothing in the views can).
#include <string>
#include <vector>

#include "natlm/ring/ring.hpp"

namespace natlm {
class Config;
}

namespace natlm::ring {

struct AlignParams {
  bool enabled = true;
  double max_correction_deg = 8.0;  ///< largest relative turn error searched per pair, degrees
  double step_deg = 0.05;           ///< search step of the relative turn, degrees
  double min_overlap_deg = 4.0;     ///< pairs overlapping less are not measured, degrees
  double min_score = 0.45;          ///< mean normalised correlation a pair's best turn needs, [0, 1]
  double measure_sigma_deg = 0.3;   ///< uncertainty of one confident pair measurement, degrees
  double prior_sigma_deg = 4.0;     ///< how far a recorded heading is expected off, degrees
  double min_contrast = 4.0;        ///< overlap std (0..255) below which a channel says nothing
  /// Photometric part: per view a gain of Y (exposure) and offsets of U and V (white balance) from
  /// the mean colours of the overlaps, least squares with priors, so the stitched ring has no steps.
  bool photometric = true;
  double gain_prior = 0.3;     ///< expected spread of the log Y gain between views
  double offset_prior = 15.0;  ///< expected spread of the U, V offsets, 0..255 units
  /// Vertical part: per view where its horizon lies against its kinematic line (the robot's head
  /// tilts a little differently in every frame), from the whole overlap's 2-D correlation at the
  /// measured turn over vertical shifts, least squares with a prior, so that the stitched ring keeps
  /// one horizon (the views' mean: nothing in them fixes the absolute level).
  bool vertical = true;
  double max_vertical_px = 16.0;    ///< largest relative vertical shift searched per pair, row units
  double vertical_min_score = 0.5;  ///< 2-D normalised correlation a pair's best shift needs, [0, 1]
  double vertical_sigma_px = 1.0;   ///< uncertainty of one pair's vertical measurement, row units
  double vertical_prior_px = 8.0;   ///< how far a view's horizon is expected off, row units
};

/// Reads ring.yml's `align:` section; a config without one gives the defaults (enabled).
AlignParams loadAlignParams(const Config& ring_config);

struct PairMeasurement {
  int a = 0, b = 0;  ///< view indices
  double turn_error_deg =
      0;                   ///< measured (heading_b + c_b) - (heading_a + c_a) minus the recorded difference
  double score = 0;        ///< normalised correlation at the best turn, [-1, 1]
  double overlap_deg = 0;  ///< overlap at the recorded headings
  bool used = false;       ///< passed min_score and was not at the edge of the search
  double vertical_px = 0;  ///< measured horizon_b - horizon_a (row units, + is down)
  double vertical_score = 0;   ///< 2-D normalised correlation at that shift
  bool vertical_used = false;  ///< passed vertical_min_score, not at the edge of the search
};

struct AlignReport {
  std::vector<double> correction_deg;              ///< per view, added to its recorded heading
  std::vector<double> y_gain, u_offset, v_offset;  ///< per view (CalibrationView's fields); 1, 0, 0 = none
  std::vector<double> horizon_px;                  ///< per view (CalibrationView::horizon_px); 0 = none
  std::vector<PairMeasurement> pairs;
  double rms_residual_deg = 0;  ///< of the used pair measurements after the corrections
};

/// Corrections for the views' headings (views keep their order). Views with fewer than two columns
/// or without overlaps keep correction 0. Throws std::invalid_argument for bad parameters.
AlignReport alignViews(const std::vector<CalibrationView>& views, const AlignParams& params);

/// Puts the report's corrections into the views (heading, Y gain, U and V offsets), ready for buildRing.
/// Throws std::invalid_argument when the report is for another number of views.
void applyAlignment(const AlignReport& report, std::vector<CalibrationView>& views);

/// A one-line-per-view summary for the CLI.
std::string describe(const AlignReport& report);

/// The views that overlap others but match none of them (every pair they are in scored below
/// min_score or hit the search's edge), in index order: something in the frame moved or was not there
/// for its neighbours (a person walking by, the robot still turning), or the overlaps show a blank
/// stretch. Worth a look at the ring picture and, most often, recording that heading again.
std::vector<int> unmatchedViews(const AlignReport& report);

}  // namespace natlm::ring
