#pragma once
// HorizonMatcher: the project's "default" heading estimator (docs/heading.md gives the reasons).
// The view around the horizon is compared with the ring as a small 2-D template: a few rows above and
// below the horizon, colour (Y, U, V) and gradient channels, each zero-mean normalised (lighting and
// white balance drop out), at several magnifications (parallax: a robot nearer the surroundings sees
// them larger in both directions) and vertical offsets (horizon error from kinematics), with columns
// weighted towards the optical axis. Scores become a distribution through a temperature, mixed with
// a uniform floor; a view without contrast gives a flat distribution.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "natlm/heading/correlation_kernel.hpp"
#include "natlm/heading/estimator.hpp"

namespace natlm::heading {

/// The mean colour and contrast terms of one template row as the per-row kernel reads them
/// (HorizonMatcher::Params::mean_weight, contrast_weight): weights, 1 / tolerance^2, caps, and the
/// line's ln Y mean, U and V means and ln stds.
struct PenaltyTerms {
  float mean_w = 0, chroma_il2 = 0, luma_il2 = 0, gain_il2 = 0, mean_cap = 0;
  float contrast_w = 0, contrast_il2 = 0, contrast_cap = 0;
  float lnY = 0, u = 0, v = 0;
  std::array<float, 3> lnStd{0, 0, 0};
  std::array<float, 3> active{0, 0, 0};  ///< 1 for a channel whose contrast is compared
};

class HorizonMatcher final : public Estimator {
 public:
  static constexpr int kChannels = 4;  // Y, U, V, dY/dbearing
  struct Params {
    int bins = HeadingLikelihood::kDefaultBins;  ///< output bins
    int work_bins = 180;  ///< correlation shifts over 360 degrees (the template's angular resolution)
    std::vector<double> scales{0.55, 0.7, 0.85, 1.0, 1.2, 1.45, 1.8, 2.3};  ///< magnifications searched
    std::vector<double> skews{0.0};  ///< oblique-view skews searched (see sampleLine), unitless
    /// Empty: the view is a magnified copy of the ring (scale warp). Otherwise the circle warp: the
    /// surroundings on a circle about the centre, the robot at 1/scale of its radius from the point it
    /// looks at, its view this many degrees off the radial direction (see buildGeometry).
    std::vector<double> obliques_deg{};
    std::vector<double> ring_rows_px{-15.0, -5.0, 5.0,
                                     15.0};  ///< template rows, px from the horizon (ring frames)
    std::vector<double> offsets_px{-20.0, -15.0, -10.0, -5.0, 0.0,
                                   5.0,   10.0,  15.0,  20.0};  ///< horizon errors searched, px
    /// With more than three offsets: the three nearest the search's centre always (0, or the
    /// tracked horizon below), the outer ones only while the best fit sits at the outermost offset
    /// evaluated (for that warp and its neighbours).
    bool adaptive_offsets = true;
    /// The horizon's offset tracked over frames (a head calibration that is off moves every frame's
    /// horizon alike): after each frame whose confidence reaches horizon_track_confidence, the centre
    /// of the adaptive search moves this share of the way to the offset that frame found. 0: the
    /// centre stays at 0 (every frame on its own).
    double horizon_track_rate = 0.0;
    double horizon_track_confidence = 0.3;
    /// The focal length, in the units of the scan's row offsets, that turns the offset found into
    /// degrees (HeadingLikelihood::horizon_offset_deg): config/horizon.yml's reference_focal_px
    /// (the image's fx when that is 0).
    double row_focal_px = 300.0;
    double band_half_px = 3.0;        ///< vertical averaging around each template row, px (ring space)
    double centre_sigma_deg = 100.0;  ///< Gaussian column weight around the optical axis, view degrees
    double view_half_deg = 40.0;      ///< widest half view angle handled, degrees
    /// The view's line is cut into this many equal parts (1: one rigid template). Each part but the
    /// middle one may slide by up to part_slack_deg against it, its best position taken: parallax
    /// moves objects at different depths by different angles, which no magnification reproduces.
    /// With a slack of 0 the parts add up to the rigid correlation exactly.
    int parts = 3;
    double part_slack_deg = 2.0;  ///< ring degrees an outer part may slide (rounded to work bins)
    int prescreen_keep = 0;       ///< hypotheses kept after a horizon-row-only pass (0: evaluate all fully)
    /// Coarse to fine (docs/heading.md, "Coarse to fine"): a coarse pass scores every shift at
    /// coarse_step_deg with all magnifications at the search's middle offset, one rigid template
    /// (the template rows, colours, mean colour and contrast terms of the full model); the full model
    /// (every offset the adaptive search reaches, the sliding parts) then runs for the coarse_scales
    /// best magnifications of each of the coarse pass's coarse_peaks best peaks (local maxima at
    /// least coarse_separation_deg apart). Within fine_reach_bins work bins of those peaks a heading
    /// scores what the full model gives; elsewhere the larger of that and the coarse score fitted to
    /// the full model's scores of the frame (least squares, a + b coarse). 0: the full model
    /// everywhere (the full search, shipped; prescreen_keep needs it).
    int coarse_peaks = 0;
    double coarse_step_deg = 4.0;
    int coarse_scales = 3;
    double coarse_separation_deg = 15.0;
    int fine_reach_bins = 4;
    bool marginalise = false;  ///< sum the hypotheses' likelihoods (true) or take the best one (false)
    double temperature = 0.8;  ///< score units per e-fold of probability
    /// The sharpness and the floor calibrated on the match's quality (quality(); docs/heading.md,
    /// "Honest likelihoods"), fitted on the project's own rendered worlds. The temperature is
    /// multiplied by exp(t0 + t1 (0.75 - q) + t2 (1 - usable) + t3 (1 - terms / max terms)), q the
    /// score per term; the uniform share is uniform_floor + (1 - uniform_floor) sigma(f0 + f1 margin
    /// + f2 (q - 0.75) + f3 (1 - usable)). Empty: the plain temperature and floor.
    std::vector<double> calibration_temperature{0.106, -0.238, -0.248, -0.468};
    std::vector<double> calibration_floor{-2.84, -1.60, 8.46, 2.67};
    double uniform_floor = 0.02;  ///< share of a uniform distribution mixed in (the view may mislead)
    /// Headings where the ring has a gap (no calibration frame saw more than half of the
    /// +-gap_reach_deg around them) score at least this quantile of the other headings' scores
    /// (0: no rule).
    double gap_quantile = 0.9;
    double gap_reach_deg = 25.0;
    /// The distribution is smoothed by a Gaussian of sd hypot(peak_blur_deg, parallax_blur_deg *
    /// |log2(scale)|) degrees, scale the winning hypothesis's magnification: a peak is only as sharp as
    /// the template's resolution allows, and a view from far off the centre (a magnification far from
    /// 1) matches the ring less exactly where it peaks. Both 0: no blur.
    double peak_blur_deg = 0.0;
    double parallax_blur_deg = 1.5;
    double min_contrast = 2.0;  ///< line std (0..255 units) below which a channel carries no information
    std::array<double, kChannels> channel_weight{1.0, 1.0, 1.0, 0.0};  ///< 0 skips a channel
    /// Zero-mean normalised correlation drops each line's mean colour, brightness and contrast; these
    /// terms bring them back as capped penalties, on the lines where some channel correlated, in a
    /// form an exposure change (Y, U - 128, V - 128 and every std times one gain) leaves alone. Per
    /// template row mean_weight * min((du^2 + dv^2) / tol^2, mean_cap), du the difference of
    /// 128 (U - 128) / Y between the line's means and the ring window's, tol = mean_chroma_tol; per
    /// hypothesis, with l_k = ln(Y / Y_ring) of row k and m their mean over the R rows,
    /// mean_weight * min(sum_k (l_k - m)^2 / ln(mean_luma_ratio)^2 + R m^2 / ln(mean_gain_ratio)^2,
    /// R mean_cap): the brightness profile must agree, a gain common to the rows costs little.
    /// mean_weight 0 switches it off (docs/heading.md, "How it works").
    double mean_weight = 0.45;      ///< score units per template row at one tolerance
    double mean_chroma_tol = 20.0;  ///< chroma difference (0..255 units at Y 128) that costs mean_weight
    double mean_luma_ratio = 1.6;   ///< brightness ratio (> 1) between rows that costs mean_weight
    double mean_gain_ratio = 3.0;   ///< brightness ratio (> 1) common to the rows that costs mean_weight
    double mean_cap = 2.0;          ///< the penalty stops growing here (tolerances squared)
    /// The contrast: per template row and channel that correlates,
    /// contrast_weight * min(((ln(std / std_ring) - l_k) / ln(contrast_ratio))^2, contrast_cap), the
    /// stds of the line and of the ring window (at least min_contrast), less the row's brightness
    /// ratio. contrast_weight 0 switches it off.
    double contrast_weight = 0.15;  ///< score units per row and channel at one tolerance
    double contrast_ratio = 1.6;    ///< std ratio (> 1) that costs contrast_weight
    double contrast_cap = 2.0;      ///< the penalty stops growing here (tolerances squared)
    /// Correlate in int16 fixed point (twice the samples per instruction) instead of float; the
    /// scores agree to about 1e-4 (correlation_kernel.hpp).
    bool fixed_point = true;
    /// The hand-vectorised code used: "auto" (the fastest this CPU runs), or "avx512", "avx2", "sse2"
    /// (what a Nao V6 runs), "portable" to measure or compare another CPU's path here; prepare()
    /// throws if this CPU cannot run it. Every choice gives the same distribution (tested).
    std::string kernel_isa = "auto";
  };
  explicit HorizonMatcher(const Params& p);
  [[nodiscard]] std::string_view name() const override { return "default"; }
  void prepare(const ring::Ring& ring) override;
  void estimate(const HorizonScan& scan, HeadingLikelihood& out) override;
  void setRowFocalPx(double focal_px) override;
  /// The scores alone (what estimate() turns into a distribution): workScores()[c] for the view's
  /// optical axis at c * 360 / workBins() degrees of the ring. False when the view carries no
  /// information (every score equal).
  bool score(const HorizonScan& scan);
  [[nodiscard]] const std::vector<double>& workScores() const { return best_; }
  /// Several matchers on the same frames (PositionMatcher): this one reads the band `other` has
  /// integrated (other->integrateBand(scan) first, then score(scan) here) instead of its own.
  void useBandOf(const HorizonMatcher* other);
  void integrateBand(const HorizonScan& scan) { integrate(scan); }  // (score() alone never stores the band)
  /// A cheap look: the best score of any hypothesis and heading on the horizon's template row alone.
  double screen(const HorizonScan& scan);
  [[nodiscard]] const Params& params() const { return p_; }
  /// The last score()'s horizon offset, in the scan's row units (+ is down): the winning
  /// hypothesis's offset, refined by a parabola through its neighbours' best scores. 0 when the view
  /// said nothing.
  [[nodiscard]] double horizonOffsetPx() const { return horizonPx_; }
  /// The best score of the last score() (the winning hypothesis at its best heading).
  [[nodiscard]] double topScore() const { return hypTop_.empty() ? 0.0 : hypTop_[winner_]; }
  /// How good the last score()'s best match was, what the likelihood's sharpness is calibrated on
  /// (Params::calibration): its score per correlated (template row, colour channel) term (1 at most),
  /// how far it stands above the best heading farther than 15 degrees from it (score units), how
  /// many terms correlated, and the share of the view's weighted samples the winner could use (not
  /// outside the band, not masked).
  struct Quality {
    double per_term = 0.0, margin = 0.0, terms = 0.0, usable = 0.0;
  };
  [[nodiscard]] const Quality& quality() const { return quality_; }
  /// The adaptive search's centre (Params::horizon_track_rate), row units; 0 after prepare().
  [[nodiscard]] double horizonCentrePx() const { return centrePx_; }
  /// Moves the tracked centre towards `offset_px` by horizon_track_rate (after a confident frame).
  void trackHorizon(double offset_px);

 private:
  struct Channel {  // one template row and colour channel of the ring, padded circularly
    std::vector<float> r;
    std::vector<std::int32_t> pairs;  // r in fixed point, as the fixed-point kernel reads it
    std::vector<double> sum, sum2;    // prefix sums of r and r^2
  };
  struct Hypothesis {
    double scale, skew, oblique_deg, offset_px, screen;
    std::size_t index;
  };
  void integrate(const HorizonScan& scan);
  void sumRow(const HorizonScan& scan, int row, std::int32_t* sums);
  void scoreHypothesis(const HorizonScan& scan, const Hypothesis& h, std::size_t rowBegin,
                       std::size_t rowEnd);
  struct Geometry {  // where each line sample of a hypothesis falls, for the current camera
    int cols = -1, jmin = 0, jmax = -1, rows = -1;
    float front = 0, back = 0, row0 = 0, row1 = 0;
    std::vector<int> k0, k1;  // column footprint of sample j
    std::vector<int> r0, r1;  // row window of template row k, sample j: [k * maxLen + j]
    struct Box {              // entries of the column-box table of sample j's box on template row k
      int bottom, top;
    };
    std::vector<Box> box;         // [k * maxLen + j], as r0 / r1
    std::vector<float> cnt, inv;  // pixels in that box and 1 / pixels
    std::vector<float> w;
    double wfull = 0.0;     // w summed over the line's samples
    std::vector<float> vs;  // vertical magnification at sample j
  };
  void fillGaps();
  void buildGeometry(const HorizonScan& scan, const Hypothesis& h, Geometry& g) const;
  /// The rows part of h's geometry, its horizontal part taken from `like` (a hypothesis that differs
  /// from h only in its vertical offset, whose geometry is current).
  void buildGeometryLike(const Geometry& like, const Hypothesis& h, Geometry& g) const;
  void buildRows(const Hypothesis& h, Geometry& g) const;
  void buildColumnBoxes(const HorizonScan& scan);
  /// The band rows [first, last] any hypothesis of g's group can read (every offset, template row and
  /// sample's magnification): the column-box table is made for those rows only.
  [[nodiscard]] std::pair<int, int> rowsRead(const Geometry& g) const;
  static bool geometryCurrent(const HorizonScan& scan, const Geometry& g);
  bool sampleLine(const HorizonScan& scan, const Hypothesis& h, std::size_t row);
  void correlatePart(const Channel& ring, const std::vector<float>& line, int b0, int b1, double weight,
                     double min_std);
  /// What the correlation needs of a weighted line part's moments sw = sum a, m1 = sum a (x - 128),
  /// m2 = sum a (x - 128)^2 (momentsOf): the mean, the weighted variance sum, 1 / sqrt(var * sw), and
  /// whether the part has the contrast to correlate at all.
  struct Moments {
    double mu = 0, var = 0, k = 0;
    bool informative = false;
  };
  static Moments momentsOf(float sw, float m1, float m2, double min_std);
  void correlateColours(std::size_t row);
  struct WindowStats {
    const float *inv = nullptr, *mi = nullptr, *lnInv = nullptr;
  };
  /// The ring windows' statistics it used; inv null when the line part carries nothing (no weight,
  /// or less contrast than min_std).
  WindowStats correlateMoments(const Channel& ring, const std::vector<float>& line, int b0, int b1,
                               double weight, double min_std, const Moments& m);
  struct RowStats {  // one template row's line: Y, U, V means, ln Y; ln stds of the channels correlated
    std::array<float, 3> mean{0, 0, 0}, lnStd{0, 0, 0};
    float lnY = 0;
    std::array<const float*, 3> lnInv{nullptr, nullptr, nullptr};  // the ring windows' ln (1 / std)
  };
  /// scoreF_ -= the mean colour and contrast penalties (Params::mean_weight, contrast_weight) of
  /// template row `row` against every ring window.
  void rowPenalty(std::size_t row, const RowStats& st);
  /// scoreF_ += the parts' scores, each outer part at its best slide (parts > 1).
  void combineParts();

  Params p_;
  KernelIsa isa_ = KernelIsa::kPortable;      // chosen at prepare() (Params::kernel_isa; float or fixed)
  KernelIsa sumsIsa_ = KernelIsa::kPortable;  // the band's row sums (band_row_sums.hpp), at prepare()
  int n_ = 0, pad_ = 0, jmin_ = 0, jmax_ = 0, a0_ = 0, a1_ = 0;
  double step_ = 1.0, wsum_ = 0.0;
  float lineSw_ = 0.0f;  // the last sampled line's weights summed, and its colours' moments (sampleLine)
  std::array<float, 3> lineM1_{0, 0, 0}, lineM2_{0, 0, 0};
  std::vector<Channel> ring_;  // [row * kChannels + channel]
  // per-frame buffers, sized at prepare()
  std::vector<Geometry> geom_;
  std::array<std::vector<float>, kChannels> line_;
  std::vector<float> lineW_, lz_, acc_;
  std::vector<std::int16_t> lzFixed_;  // lz_ in fixed point (fixed_point)
  std::vector<double> score_, best_;
  std::vector<float> gapShare_;     // [work bin] share of unseen ring around it; empty: the ring has no gap
  std::vector<double> gapScratch_;  // fillGaps()'s copy of the scores
  std::vector<double> hypTop_;      // each hypothesis's best score in the last score() (adaptive offsets)
  std::size_t winner_ = 0;  // the last score()'s best hypothesis (index into hyps_; its top score in hypTop_)
  double horizonPx_ = 0.0, centrePx_ = 0.0;  // horizonOffsetPx(), horizonCentrePx()
  Quality quality_;
  std::vector<float> hypTerms_, hypUsable_;  // per hypothesis: its terms and usable share (scoreHypothesis)
  int terms_ = 0;                            // while a hypothesis is scored: terms correlated,
  double usableW_ = 0.0, fullW_ = 0.0;       // ... usable and whole weight of its rows' samples
  void measureQuality();
  /// The temperature and uniform share of the last score()'s likelihood (Params::calibration_*).
  [[nodiscard]] std::pair<double, double> calibrated() const;
  int tracked_ = 0;            // confident frames trackHorizon() has seen
  double spreadPx2_ = 0.0;     // their mean squared innovation (trackHorizon)
  std::size_t midOffset_ = 0;  // the adaptive search's middle offset (index)
  void refineHorizon();
  std::vector<float> blur_;  // scratch of the blur: bins plus the kernel's reach on both sides
  std::vector<Hypothesis> hyps_, kept_;
  // Coarse to fine (Params::coarse_peaks; horizon_matcher_coarse.cpp)
  std::unique_ptr<HorizonMatcher> coarse_;   // the coarse pass (its own work bins, one rigid template)
  std::vector<float> coarseScore_;           // (in the coarse matcher) [group * n_ + shift], coarsePass
  std::vector<std::uint8_t> groupOn_;        // [group] evaluated this frame (column boxes built)
  std::vector<std::uint8_t> inWindow_;       // [work bin] within fine_reach_bins of a peak
  std::vector<float> coarseAll_, coarseOn_;  // [coarse bin] the coarse scores' max over all / chosen groups
  std::vector<int> peaks_;                   // [peak] coarse bin
  /// (the coarse matcher) every group's score at offset index `offset`; false when none correlated.
  bool coarsePass(const HorizonScan& scan, std::size_t offset);
  void prepareCoarse(const ring::Ring& ring);
  /// groupOn_ and inWindow_ from the coarse pass's peaks.
  void selectFine();
  /// best_ outside the windows: at least the coarse score fitted to the full model's.
  void fillFromCoarse();
  // The ring windows' statistics, tabulated per window span for every window start a hypothesis can
  // use (they depend on the ring and the span only, not on the frame): a few spans at a time, filled
  // on first use and the least recently used replaced (horizon_matcher_windows.cpp).
  struct SpanTable {
    int span = -1;
    std::uint64_t used = 0;
    std::vector<float> inv, mi, lnInv;  // [table channel * tableLen_ + start - tableBase_]
    std::vector<float> lnY, u, v;       // [template row * tableLen_ + ...]: ln Y, chroma means
    std::vector<std::uint8_t> done;     // [table channel], then [channels + row] for the means
  };
  std::vector<SpanTable> tables_;
  std::vector<int> tableOfSpan_;   // [span] -> index into tables_, or -1
  std::vector<int> tableChannel_;  // [ring channel] -> table channel, or -1 (channel weight 0)
  int tableBase_ = 0, tableLen_ = 0, tableChannels_ = 0;
  std::uint64_t tableClock_ = 0;
  bool allSpans_ = false;  // tabulate every span even when reading another's band (the coarse pass)
  void prepareTables();
  SpanTable& tableFor(int span);
  /// The windows [first + c, first + c + span) of ring channel `ch`: 1 / std (at least 1 / min_std),
  /// inv * (mean - zero) (parts > 1), ln inv (contrast_weight > 0), each readable for c <
  /// roundUpToShiftBlock(n_).
  WindowStats windowStats(std::size_t ch, int first, int span, double min_std);
  struct WindowMeans {
    const float *lnY, *u, *v;
  };
  WindowMeans windowMeansOf(std::size_t row, int first, int span);
  // The warps' bearings and weights, per geometry (scale, skew, oblique) at prepare: edge[m] the
  // bearing of ring offset (m - 0.5) step, weight and vertical magnification per sample j
  // (buildGeometry reads them; index + geoReach_ (+ 1 for edges)).
  struct WarpTable {
    std::vector<double> edge;
    std::vector<float> w, vs;
  };
  std::vector<WarpTable> warps_;
  int geoReach_ = 0;
  void prepareWarps();
  PenaltyTerms penalty_;                   // the terms' constants, set at prepare()
  std::vector<float> lumaSum_, lumaSum2_;  // [work bin] the rows' brightness log-ratios summed, and squared
  int lumaRows_ = 0;                       // rows summed there (the hypothesis being scored)
  std::vector<float> zeros_;  // [work bin] the ring's ln (1 / std) for a channel without contrast
  std::vector<float> scoreF_;
  std::vector<float> partScore_;  // [part * partStride_ + work bin] while a hypothesis is scored (parts > 1)
  std::size_t partStride_ = 0, partPad_ = 0;
  int slackBins_ = 0;  // part_slack_deg in work bins
  std::size_t centreRow_ = 0;
  /// Fixed-point step of the integral image: 1 / kIntegralOne of a 0..255 unit.
  static constexpr int kIntegralOne = 128;
  std::vector<std::int32_t> integral_;  // [(row * stride_ + col) * 4 + {Y, U, V, invalid}], see integrate()
  std::vector<std::int32_t> colSum_;    // one row in fixed point, four planes
  std::vector<std::int32_t> rowSums_;   // one row's running sums, when no other matcher reads the band
  std::vector<std::vector<std::int32_t>> boxes_;  // per geometry (scale, skew, oblique): buildColumnBoxes
  std::vector<std::pair<int, int>> boxRows_;      // per geometry: the rows its table holds (rowsRead)
  const HorizonMatcher* shared_ = nullptr;        // whose integral image to read (null: our own)
  std::size_t stride_ = 0, maxLen_ = 0;
};

/// exp((score - max) / temperature) over work bins, interpolated into out.p's bins, smoothed by a
/// circular Gaussian of blur_sd_deg when that is > 0 (`scratch` holds out.p's bins plus 2 * 3 sd then),
/// mixed with a
/// uniform share, then summarised; a flat distribution when `informative` is false.
void likelihoodFromScores(const std::vector<double>& scores, bool informative, double temperature,
                          double uniform_floor, HeadingLikelihood& out, double blur_sd_deg = 0.0,
                          std::vector<float>* scratch = nullptr);

}  // namespace natlm::heading
