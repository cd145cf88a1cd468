#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "natlm/core/config.hpp"
#include "natlm/heading/baselines.hpp"
#include "natlm/heading/correlation_kernel.hpp"
#include "natlm/heading/estimator.hpp"
#include "natlm/heading/horizon_matcher.hpp"
#include "natlm/heading/position_matcher.hpp"

namespace natlm::heading {
namespace {

RegionBinning::Params loadBinningParams(const Config* params) {
  RegionBinning::Params p;
  if (params && params->has("binning")) {
    const Config c = params->section("binning");
    p.regions = c.integer("regions", 2, 3600);
    p.equal_threshold = static_cast<float>(c.number("equal_threshold", 0.0, 765.0));
  }
  return p;
}

}  // namespace

PositionMatcher::Params loadDefaultParams(const Config* params) {
  HorizonMatcher::Params p;
  if (params) p.bins = params->integer("bins", 8, 3600);
  if (params && params->has("default")) {
    const Config c = params->section("default");
    p.work_bins = c.integer("work_bins", 36, 3600);
    p.scales = c.numbers("scales");
    p.skews = c.numbers("skews");
    p.obliques_deg = c.numbers("obliques_deg");
    p.view_half_deg = c.number("view_half_deg", 5.0, 89.0);
    p.centre_sigma_deg = c.number("centre_sigma_deg", 1.0, 180.0);
    p.ring_rows_px = c.numbers("ring_rows_px");
    p.offsets_px = c.numbers("offsets_px");
    p.adaptive_offsets = c.boolean("adaptive_offsets");
    // (optional: configs written before them track nothing)
    p.horizon_track_rate = c.numberOr("horizon_track_rate", 0.0, 0.0, 1.0);
    p.horizon_track_confidence = c.numberOr("horizon_track_confidence", 0.3, 0.0, 1.0);
    p.band_half_px = c.number("band_half_px", 0.0, 100.0);
    p.parts = c.integer("parts", 1, 16);
    p.part_slack_deg = c.number("part_slack_deg", 0.0, 30.0);
    p.temperature = c.number("temperature", 1e-4, 100.0);
    // (optional: configs written before them have no calibration)
    p.calibration_temperature =
        c.has("calibration_temperature") ? c.numbers("calibration_temperature") : std::vector<double>{};
    p.calibration_floor = c.has("calibration_floor") ? c.numbers("calibration_floor") : std::vector<double>{};
    for (const auto* v : {&p.calibration_temperature, &p.calibration_floor})
      if (!v->empty() && v->size() != 4)
        throw ConfigError(c.origin() +
                          ": keys 'default.calibration_temperature' and 'default.calibration_floor' need 4 "
                          "numbers each (or [])");
    p.marginalise = c.boolean("marginalise");
    p.prescreen_keep = c.integer("prescreen_keep", 0, 10000);
    // (optional: a config without them searches coarse to fine with these values)
    p.coarse_peaks = c.integerOr("coarse_peaks", p.coarse_peaks, 0, 8);
    p.coarse_step_deg = c.numberOr("coarse_step_deg", p.coarse_step_deg, 0.1, 10.0);
    p.coarse_scales = c.integerOr("coarse_scales", p.coarse_scales, 1, 32);
    p.coarse_separation_deg = c.numberOr("coarse_separation_deg", p.coarse_separation_deg, 0.0, 180.0);
    p.fine_reach_bins = c.integerOr("fine_reach_bins", p.fine_reach_bins, 0, 900);
    if (p.coarse_peaks > 0 && p.prescreen_keep > 0)
      throw ConfigError(c.origin() + ": key 'default.prescreen_keep' needs 'default.coarse_peaks: 0'");
    p.uniform_floor = c.number("uniform_floor", 0.0, 1.0);
    p.gap_quantile = c.number("gap_quantile", 0.0, 1.0);
    p.gap_reach_deg = c.number("gap_reach_deg", 1.0, 90.0);
    p.peak_blur_deg = c.number("peak_blur_deg", 0.0, 30.0);
    p.parallax_blur_deg = c.number("parallax_blur_deg", 0.0, 30.0);
    p.min_contrast = c.number("min_contrast", 0.0, 255.0);
    p.fixed_point = c.boolean("fixed_point");
    p.kernel_isa = c.stringOr("kernel_isa", "auto");
    if (KernelIsa isa{}; p.kernel_isa != "auto" && !kernelIsaFromName(p.kernel_isa, isa))
      throw ConfigError(c.origin() + ": key 'default.kernel_isa' is '" + p.kernel_isa +
                        "', not one of auto, avx512, avx2, sse2, portable");
    p.mean_weight = c.number("mean_weight", 0.0, 100.0);
    p.mean_chroma_tol = c.number("mean_chroma_tol", 0.1, 255.0);
    p.mean_luma_ratio = c.number("mean_luma_ratio", 1.01, 100.0);
    p.mean_gain_ratio = c.number("mean_gain_ratio", 1.01, 1e6);
    p.mean_cap = c.number("mean_cap", 0.01, 1e6);
    p.contrast_weight = c.number("contrast_weight", 0.0, 100.0);
    p.contrast_ratio = c.number("contrast_ratio", 1.01, 100.0);
    p.contrast_cap = c.number("contrast_cap", 0.01, 1e6);
    const auto w = c.numbers("channel_weight");
    if (w.size() != p.channel_weight.size())
      throw ConfigError(c.origin() + ": key 'default.channel_weight' needs 4 numbers (Y, U, V, gradient)");
    std::copy(w.begin(), w.end(), p.channel_weight.begin());
  }
  PositionMatcher::Params pm;
  pm.plain = p;
  pm.warped = p;
  pm.warped.obliques_deg.clear();
  pm.warped.peak_blur_deg = pm.warped.parallax_blur_deg = 0.0;  // (the positions model parallax themselves)
  pm.warped.gap_quantile = 0.0;  // (a warped panorama's holes are filled from their neighbours)
  pm.warped.parts = 1;           // (one rigid template per position: docs/heading.md, "How it works")
  pm.warped.calibration_temperature.clear();  // (fitted on the plain matcher's scores)
  pm.warped.calibration_floor.clear();
  pm.warped.scales = {0.85, 1.0, 1.18};
  if (params && params->has("default")) {
    const Config c = params->section("default").section("positions");
    pm.spacing_m = c.number("spacing_m", 0.0, 100.0);
    pm.half_length_m = c.number("half_length_m", 0.0, 100.0);
    pm.half_width_m = c.number("half_width_m", 0.0, 100.0);
    pm.min_clearance_m = c.number("min_clearance_m", 0.0, 100.0);
    pm.min_coverage = c.number("min_coverage", 0.0, 1.0);
    pm.keep_positions = c.integer("keep_positions", 0, 10000);
    pm.warped.scales = c.numbers("scales");
  }
  if (params) {  // the whole of heading.yml is read: refuse what no estimator reads
    (void)loadBinningParams(params);
    params->rejectUnknownKeys();
  }
  return pm;
}

void Estimator::setRowFocalPx(double focal_px) {
  if (!(focal_px > 0.0) || !std::isfinite(focal_px))
    throw std::invalid_argument("row focal length must be finite and > 0");
}

std::vector<std::string> methodNames() { return {"binning", "xcorr", "default"}; }

std::unique_ptr<Estimator> makeEstimator(std::string_view method, const Config* params) {
  // Every method checks the whole file (each estimator's section, unknown keys).
  if (method == "binning") {
    const RegionBinning::Params p = loadBinningParams(params);
    if (params) (void)loadDefaultParams(params);
    return std::make_unique<RegionBinning>(p);
  }
  if (method == "xcorr") {
    if (params) (void)loadDefaultParams(params);
    return std::make_unique<CrossCorrelation>(CrossCorrelation::Params{});
  }
  if (method == "default") return std::make_unique<PositionMatcher>(loadDefaultParams(params));
  throw std::invalid_argument("unknown heading method '" + std::string(method) +
                              "' (known: binning, xcorr, default)");
}

}  // namespace natlm::heading
