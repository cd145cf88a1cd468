#pragma once
// Heading scoring: how well a method's likelihoods point at the true centre-heading.
// Figures follow dataset-format.md "Scoring" and the source report's section 4.3 table
// (local-maximum %, global-maximum %, ratio); docs/evaluate.md defines every figure.
//
// Inputs : a dataset (frames.csv with centre_heading_deg), a results file, a method name.
// Outputs: HeadingScores (overall, near/far split, calibration, per-frame scores).
#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "natlm/dataset/dataset.hpp"
#include "natlm/eval/results_io.hpp"

namespace natlm::eval {

inline constexpr double kHitToleranceDeg = 5.0;     ///< a maximum within this of the truth is a hit
inline constexpr double kWithinDeg = 10.0;          ///< "share within 10 deg"
inline constexpr double kNearFarRadiusM = 2.0;      ///< near: truth within this of the centre spot
inline constexpr double kProbabilityFloor = 1e-12;  ///< floor before the log, so a zero is not +inf
inline constexpr int kCalibrationBins = 10;         ///< reliability bins over predicted mass [0, 1]
inline constexpr double kHalfDeg = 90.0;            ///< the correct half: within this of the truth

// ---- primitives on one distribution p[0..N) (bin k centred on k*360/N deg) ----
/// Lowest index of the largest bin.
std::size_t argmaxBin(const std::vector<double>& p);
[[nodiscard]] inline double binCentreDeg(std::size_t k, std::size_t n) {
  return static_cast<double>(k) * 360.0 / static_cast<double>(n);
}
/// Local maxima with circular neighbours, plateau-aware: a maximal run of equal bins higher than the
/// bins on both sides counts once, at the centre of the run (may fall between two bin centres).
/// A completely flat distribution has none. Degrees in [0, 360).
std::vector<double> localMaximaDeg(const std::vector<double>& p);
/// Sum of the bins whose centre lies within `radius_deg` of `centre_deg` (circular, inclusive).
double massWithinDeg(const std::vector<double>& p, double centre_deg, double radius_deg);
/// The mass on the half of the circle centred on `truth_deg`: bins less than 90 deg away count
/// whole, a bin exactly 90 deg away counts half (so a flat distribution puts 0.5 there).
double massOnHalf(const std::vector<double>& p, double truth_deg);
/// -ln(max(p[k], 1e-12) / (360/N)) for the bin k that contains `truth_deg`; ln 360 for a uniform p.
double negLogDensityPerDeg(const std::vector<double>& p, double truth_deg);

/// One frame of one method.
struct FrameScore {
  std::string image;
  long line = 0;                   ///< line in frames.csv
  std::size_t record = 0;          ///< index into ResultsFile::records
  double truth_deg = 0.0;          ///< true centre-heading
  std::optional<double> radius_m;  ///< distance of the true position from the centre spot
  double argmax_deg = 0.0;
  double error_deg = 0.0;         ///< circular |argmax - truth|, [0, 180]
  double signed_error_deg = 0.0;  ///< argmax - truth in [-180, 180), + counter-clockwise
  bool global_hit = false;
  bool local_hit = false;          ///< any local maximum (or the global one) within 5 deg
  double mass_near_truth = 0.0;    ///< probability within 5 deg of the truth
  double mass_near_peak = 0.0;     ///< probability within 5 deg of the argmax (calibration's prediction)
  bool correct_half = false;       ///< the argmax less than 90 deg from the truth
  double mass_correct_half = 0.0;  ///< probability on the half centred on the truth (massOnHalf)
  double peak_bin = 0.0;           ///< the largest bin's probability
  double nll = 0.0;                ///< negative log density at the truth, per degree
  double confidence = 0.0;         ///< "confidence" key, else the largest bin
  double elapsed_us = 0.0;
};

/// Scores one distribution against a truth (the per-frame definitions in one place).
FrameScore scoreFrame(const std::vector<double>& p, double truth_deg, std::optional<double> confidence);
/// What can be said of a distribution without a truth: argmax_deg, mass_near_peak and confidence;
/// truth_deg, error_deg, signed_error_deg, mass_near_truth and nll are NaN, the hits false.
FrameScore describeFrame(const std::vector<double>& p, std::optional<double> confidence);

/// Aggregates over a set of frames. Percentages are 0..100; NaN where undefined (no frames, ratio with
/// no local hits).
struct HeadingFigures {
  std::size_t frames = 0;
  double local_pct = 0.0, global_pct = 0.0;
  double ratio_pct = 0.0;  ///< global / local * 100, as the report prints it
  double median_error_deg = 0.0;
  double within10_pct = 0.0;
  double mean_mass_near_truth = 0.0;
  double mean_nll = 0.0;            ///< nats; uniform = ln 360 = 5.886
  double confident_half_pct = 0.0;  ///< global-max accuracy on the ceil(n/2) most confident frames
  /// The symmetry breaker's figures: the share of frames whose argmax lies on the correct half (less
  /// than 90 deg from the truth), the mean mass on that half (0.5 for a flat distribution), and how
  /// many of the ceil(n/2) most confident frames have their argmax on the wrong half (what sends a
  /// filter to the mirrored pose).
  double correct_half_pct = 0.0;
  double mean_mass_correct_half = 0.0;
  std::size_t confident_wrong_half = 0;
  std::size_t confident_frames = 0;  ///< ceil(n/2): the frames confident_wrong_half counts among
  /// Median of signed_error_deg over the frames with error_deg <= kWithinDeg (NaN when none): a
  /// ring turned by b degrees (its zero not where the field's is) moves every peak by about b.
  double bias_deg = 0.0;
  std::size_t bias_frames = 0;  ///< the frames bias_deg is the median of
  double mean_elapsed_us = 0.0, p95_elapsed_us = 0.0;
  double sd_elapsed_us = 0.0;  ///< sample standard deviation (n-1), as the report's speed table
};
HeadingFigures summariseFrames(const std::vector<FrameScore>& frames);

/// Frames without a true centre-heading (recorded at a venue, say): what a method says of them.
struct UnscoredFigures {
  std::size_t frames = 0;
  double median_confidence = 0.0;
  double median_mass_near_peak = 0.0;  ///< probability within 5 deg of the argmax
  double clear_peak_pct = 0.0;         ///< frames with at least half the mass within 5 deg of the argmax
  double flat_pct = 0.0;               ///< frames whose largest bin is below 1.5 / N: the method says nothing
  double mean_elapsed_us = 0.0, p95_elapsed_us = 0.0;
};
/// Over the frames of describeFrame() (`bins` = N of the distributions). NaN where undefined.
UnscoredFigures summariseUnscored(const std::vector<FrameScore>& frames, std::size_t bins);

struct CalibrationBin {
  double lo = 0.0, hi = 0.0;  ///< predicted-mass range [lo, hi) (the last bin includes 1)
  std::size_t frames = 0;
  double mean_predicted = 0.0;  ///< mean mass within 5 deg of the argmax
  double hit_rate = 0.0;        ///< observed global-max hit rate, 0..1
};

struct HeadingScores {
  std::string method;
  std::size_t bins = 0;           ///< N of the method's distributions
  HeadingFigures all, near, far;  ///< near: radius <= 2 m; far: > 2 m (frames with a true position)
  std::vector<CalibrationBin> calibration;
  double calibration_error = 0.0;     ///< expected calibration error: sum frames/n * |predicted - hit rate|
  std::size_t frames_with_truth = 0;  ///< frames.csv rows with centre_heading_deg
  std::size_t frames_scored = 0;
  std::size_t frames_missing = 0;     ///< with truth but no result of this method
  std::size_t results_unmatched = 0;  ///< results whose image is not in frames.csv
  std::size_t results_no_truth = 0;   ///< results for frames without a true centre-heading
  std::vector<FrameScore> frames;     ///< in frames.csv order
  /// Frames without a true centre-heading that have a result (describeFrame), in frames.csv order,
  /// and what they say together.
  std::vector<FrameScore> unscored;
  UnscoredFigures without_truth;
};

/// Methods in `results`, in order of first appearance.
std::vector<std::string> methodsIn(const ResultsFile& results);
/// Joins `results` of `method` with `ds.frames` on image and scores every frame with a truth.
HeadingScores scoreHeading(const dataset::Dataset& ds, const ResultsFile& results, const std::string& method);

/// The report's table first, then the further figures, near/far, calibration. Aligned columns.
void printHeadingTable(std::ostream& out, const std::vector<HeadingScores>& scores);
/// All figures (not the per-frame scores) as one JSON object.
void writeHeadingJson(std::ostream& out, const std::vector<HeadingScores>& scores,
                      const std::string& dataset);

}  // namespace natlm::eval
