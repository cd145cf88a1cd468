// Heading scores as an aligned table (stdout) and as JSON (--json). Figures: docs/evaluate.md.
#include <algorithm>
#include <ostream>

#include <nlohmann/json.hpp>

#include "natlm/eval/heading_scoring.hpp"
#include "report_format.hpp"
#include "stats.hpp"

namespace natlm::eval {
namespace {
using detail::fmt;
using detail::pad;
using Json = nlohmann::ordered_json;  // (members in the order written)

int methodWidth(const std::vector<HeadingScores>& scores) {
  std::size_t w = 6;
  for (const auto& s : scores) w = std::max(w, s.method.size());
  return -static_cast<int>(w + 2);
}

void figuresRow(std::ostream& out, const HeadingFigures& g) {
  out << pad(std::to_string(g.frames), 7) << pad(fmt(g.local_pct), 9) << pad(fmt(g.global_pct), 10)
      << pad(fmt(g.ratio_pct), 8) << pad(fmt(g.median_error_deg, 1), 9) << pad(fmt(g.within10_pct, 1), 10)
      << pad(fmt(g.mean_mass_near_truth, 3), 9) << pad(fmt(g.mean_nll, 3), 8) << "\n";
}

Json figuresJson(const HeadingFigures& g) {
  return Json{{"frames", g.frames},
              {"local_max_pct", g.local_pct},
              {"global_max_pct", g.global_pct},
              {"ratio_pct", g.ratio_pct},
              {"median_error_deg", g.median_error_deg},
              {"within_10deg_pct", g.within10_pct},
              {"mean_mass_within_5deg", g.mean_mass_near_truth},
              {"mean_nll_per_deg", g.mean_nll},
              {"confident_half_accuracy_pct", g.confident_half_pct},
              {"correct_half_pct", g.correct_half_pct},
              {"mean_mass_correct_half", g.mean_mass_correct_half},
              {"confident_wrong_half", g.confident_wrong_half},
              {"confident_frames", g.confident_frames},
              {"mean_elapsed_us", g.mean_elapsed_us},
              {"sd_elapsed_us", g.sd_elapsed_us},
              {"p95_elapsed_us", g.p95_elapsed_us},
              {"bias_deg", g.bias_deg},
              {"bias_frames", g.bias_frames}};
}

}  // namespace

void printHeadingTable(std::ostream& out, const std::vector<HeadingScores>& scores) {
  const int mw = methodWidth(scores);
  // 1. The report's table (section 4.3), in its column order; beside it, the symmetry breaker's
  // figures: argmax on the correct half, the mean mass there, wrong-half argmaxes among the most
  // confident half of the frames.
  out << pad("method", mw) << pad("local max %", 12) << pad("global max %", 14) << pad("ratio %", 9) << " | "
      << pad("correct half %", 15) << pad("mass on half", 13) << pad("wrong half in top half", 23) << "\n";
  for (const auto& s : scores)
    out << pad(s.method, mw) << pad(fmt(s.all.local_pct), 12) << pad(fmt(s.all.global_pct), 14)
        << pad(fmt(s.all.ratio_pct), 9) << " | " << pad(fmt(s.all.correct_half_pct, 1), 15)
        << pad(fmt(s.all.mean_mass_correct_half, 3), 13)
        << pad(std::to_string(s.all.confident_wrong_half) + " of " + std::to_string(s.all.confident_frames),
               23)
        << "\n";
  // 2. The further figures.
  out << "\n"
      << pad("method", mw) << pad("median err deg", 15) << pad("<=10 deg %", 11) << pad("mass 5deg", 10)
      << pad("NLL/deg", 8) << pad("top-half acc %", 15) << pad("mean us", 10) << pad("sd us", 9)
      << pad("p95 us", 10) << pad("scored", 7) << pad("missing", 8) << "\n";
  for (const auto& s : scores)
    out << pad(s.method, mw) << pad(fmt(s.all.median_error_deg, 1), 15) << pad(fmt(s.all.within10_pct, 1), 11)
        << pad(fmt(s.all.mean_mass_near_truth, 3), 10) << pad(fmt(s.all.mean_nll, 3), 8)
        << pad(fmt(s.all.confident_half_pct, 1), 15) << pad(fmt(s.all.mean_elapsed_us, 1), 10)
        << pad(fmt(s.all.sd_elapsed_us, 1), 9) << pad(fmt(s.all.p95_elapsed_us, 1), 10)
        << pad(std::to_string(s.frames_scored), 7) << pad(std::to_string(s.frames_missing), 8) << "\n";
  // 3. Near / far from the centre spot (parallax grows with the distance; report section 5).
  out << "\n"
      << pad("method", mw) << pad("subset", -8) << pad("frames", 7) << pad("local%", 9) << pad("global%", 10)
      << pad("ratio%", 8) << pad("med deg", 9) << pad("<=10 %", 10) << pad("mass5", 9) << pad("NLL", 8)
      << "\n";
  for (const auto& s : scores) {
    out << pad(s.method, mw) << pad("<=2 m", -8);
    figuresRow(out, s.near);
    out << pad(s.method, mw) << pad(">2 m", -8);
    figuresRow(out, s.far);
  }
  // 4. Reliability: does the mass near the peak predict how often the peak is right?
  out << "\ncalibration (predicted = mass within 5 deg of the argmax, observed = global-max hit rate)\n"
      << pad("method", mw) << pad("bin", -12) << pad("frames", 7) << pad("predicted", 10)
      << pad("observed", 9) << "\n";
  for (const auto& s : scores) {
    for (const auto& c : s.calibration) {
      if (!c.frames) continue;
      out << pad(s.method, mw) << pad(fmt(c.lo, 1) + "-" + fmt(c.hi, 1), -12)
          << pad(std::to_string(c.frames), 7) << pad(fmt(c.mean_predicted, 3), 10)
          << pad(fmt(c.hit_rate, 3), 9) << "\n";
    }
    out << pad(s.method, mw) << "expected calibration error " << fmt(s.calibration_error, 3) << "\n";
  }
  // 5. Orientation: a ring whose zero is turned against the field's moves every peak by the same angle.
  out << "\norientation (median signed error argmax - truth, + counter-clockwise, over the frames\n"
      << "within 10 deg; a ring turned by b degrees moves every peak by about b)\n"
      << pad("method", mw) << pad("frames", 7) << pad("bias deg", 9) << "\n";
  for (const auto& s : scores)
    out << pad(s.method, mw) << pad(std::to_string(s.all.bias_frames), 7)
        << pad((s.all.bias_deg > 0 ? "+" : "") + fmt(s.all.bias_deg, 2), 9) << "\n";
  // 6. Frames without ground truth (when there are any): what each method says, nothing to score.
  const bool unscored = std::any_of(scores.begin(), scores.end(),
                                    [](const HeadingScores& s) { return s.without_truth.frames > 0; });
  if (!unscored) return;
  out << "\nframes without ground truth (what each method says of them; nothing to score them against:\n"
      << "clear peak = at least half the mass within 5 deg of the argmax, flat = largest bin < 1.5 / N)\n"
      << pad("method", mw) << pad("frames", 7) << pad("confidence", 11) << pad("mass 5deg", 10)
      << pad("clear peak %", 13) << pad("flat %", 8) << pad("mean us", 10) << pad("p95 us", 10) << "\n";
  for (const auto& s : scores) {
    const UnscoredFigures& u = s.without_truth;
    out << pad(s.method, mw) << pad(std::to_string(u.frames), 7) << pad(fmt(u.median_confidence, 3), 11)
        << pad(fmt(u.median_mass_near_peak, 3), 10) << pad(fmt(u.clear_peak_pct, 1), 13)
        << pad(fmt(u.flat_pct, 1), 8) << pad(fmt(u.mean_elapsed_us, 1), 10)
        << pad(fmt(u.p95_elapsed_us, 1), 10) << "\n";
  }
  out << "(medians of the confidence and of the mass within 5 deg of the argmax)\n";
}

void writeHeadingJson(std::ostream& out, const std::vector<HeadingScores>& scores,
                      const std::string& dataset) {
  Json methods = Json::array();
  for (const auto& s : scores) {
    const UnscoredFigures& u = s.without_truth;
    Json calibration = Json::array();
    for (const auto& c : s.calibration)
      calibration.push_back(Json{{"lo", c.lo},
                                 {"hi", c.hi},
                                 {"frames", c.frames},
                                 {"mean_predicted", c.frames ? c.mean_predicted : detail::kNaN},
                                 {"hit_rate", c.frames ? c.hit_rate : detail::kNaN}});
    methods.push_back(
        Json{{"method", s.method},
             {"bins", s.bins},
             {"frames_with_truth", s.frames_with_truth},
             {"frames_scored", s.frames_scored},
             {"frames_missing", s.frames_missing},
             {"results_unmatched", s.results_unmatched},
             {"results_no_truth", s.results_no_truth},
             {"all", figuresJson(s.all)},
             {"near", figuresJson(s.near)},
             {"far", figuresJson(s.far)},
             {"without_truth", Json{{"frames", u.frames},
                                    {"median_confidence", u.median_confidence},
                                    {"median_mass_within_5deg_of_peak", u.median_mass_near_peak},
                                    {"clear_peak_pct", u.clear_peak_pct},
                                    {"flat_pct", u.flat_pct},
                                    {"mean_elapsed_us", u.mean_elapsed_us},
                                    {"p95_elapsed_us", u.p95_elapsed_us}}},
             {"calibration_error", s.calibration_error},
             {"calibration", std::move(calibration)}});
  }
  const Json doc{{"dataset", dataset},
                 {"hit_tolerance_deg", kHitToleranceDeg},
                 {"near_far_radius_m", kNearFarRadiusM},
                 {"methods", std::move(methods)}};
  out << doc.dump(1) << "\n";  // (NaN and infinity are written as null: an undefined figure)
}

}  // namespace natlm::eval
