// Sequence scores as an aligned table and as JSON. Figures: docs/evaluate.md.
#include <optional>
#include <ostream>

#include <nlohmann/json.hpp>

#include "natlm/eval/sequence_scoring.hpp"
#include "report_format.hpp"

namespace natlm::eval {
namespace {
using detail::fmt;
using detail::pad;
using Json = nlohmann::ordered_json;  // (members in the order written)

void row(std::ostream& out, const RobotScores& s) {
  out << pad(s.robot ? std::to_string(s.robot) : "all", -7) << pad(std::to_string(s.scored), 7)
      << pad(std::to_string(s.missing), 8) << pad(fmt(s.position_median_m, 3), 9)
      << pad(fmt(s.position_p95_m, 3), 9) << pad(fmt(s.heading_median_deg, 1), 9)
      << pad(fmt(s.heading_p95_deg, 1), 9) << pad(fmt(s.correct_half_pct, 1), 8)
      << pad(fmt(s.correct_half_settled_pct, 1), 11)
      << pad(std::to_string(s.recovered) + "/" + std::to_string(s.kidnaps), 9)
      << pad(fmt(s.recover_median_s, 2), 10) << "\n";
}

Json robotJson(const RobotScores& s) {
  return Json{{"robot", s.robot},
              {"rows", s.rows},
              {"scored", s.scored},
              {"missing", s.missing},
              {"position_median_m", s.position_median_m},
              {"position_p95_m", s.position_p95_m},
              {"heading_median_deg", s.heading_median_deg},
              {"heading_p95_deg", s.heading_p95_deg},
              {"correct_half_pct", s.correct_half_pct},
              {"settled", s.settled},
              {"correct_half_settled_pct", s.correct_half_settled_pct},
              {"kidnaps", s.kidnaps},
              {"recovered", s.recovered},
              {"recover_median_s", s.recover_median_s},
              {"recover_max_s", s.recover_max_s},
              {"flips", s.flips}};
}

Json orNull(const std::optional<double>& x) { return x ? Json(*x) : Json(nullptr); }

}  // namespace

void printSequenceTable(std::ostream& out, const SequenceScores& scores) {
  out << pad("robot", -7) << pad("scored", 7) << pad("missing", 8) << pad("pos med", 9) << pad("pos p95", 9)
      << pad("hdg med", 9) << pad("hdg p95", 9) << pad("half %", 8) << pad("settled %", 11) << pad("recov", 9)
      << pad("recov s", 10) << "\n";
  out << pad("", -7) << pad("", 7) << pad("", 8) << pad("m", 9) << pad("m", 9) << pad("deg", 9)
      << pad("deg", 9) << "\n";
  for (const auto& r : scores.robots) row(out, r);
  row(out, scores.overall);
  if (!scores.kidnaps.empty()) {
    out << "\nkidnaps\n"
        << pad("robot", -7) << pad("t s", 9) << pad("jump m", 9) << pad("mirror", 8) << pad("recover s", 11)
        << "\n";
    for (const auto& k : scores.kidnaps)
      out << pad(std::to_string(k.robot), -7) << pad(fmt(k.t_s, 2), 9) << pad(fmt(k.jump_m, 2), 9)
          << pad(k.mirrored ? "yes" : "no", 8) << pad(k.recover_s ? fmt(*k.recover_s, 2) : "never", 11)
          << "\n";
  }
  if (!scores.flips.empty()) {
    out << "\nflips (wrong half with no kidnap)\n"
        << pad("robot", -7) << pad("t s", 9) << pad("wrong s", 9) << pad("recover s", 11) << "\n";
    for (const auto& f : scores.flips)
      out << pad(std::to_string(f.robot), -7) << pad(fmt(f.t_s, 2), 9) << pad(fmt(f.wrong_s, 2), 9)
          << pad(f.recover_s ? fmt(*f.recover_s, 2) : "never", 11) << "\n";
  }
  if (scores.poses_unmatched)
    out << "\n" << scores.poses_unmatched << " pose estimate(s) matched no sequence row\n";
}

void writeSequenceJson(std::ostream& out, const SequenceScores& scores, const std::string& dataset) {
  Json robots = Json::array(), kidnaps = Json::array(), flips = Json::array();
  for (const auto& r : scores.robots) robots.push_back(robotJson(r));
  for (const auto& k : scores.kidnaps)
    kidnaps.push_back(Json{{"robot", k.robot},
                           {"t_s", k.t_s},
                           {"jump_m", k.jump_m},
                           {"mirrored", k.mirrored},
                           {"recover_s", orNull(k.recover_s)}});
  for (const auto& f : scores.flips)
    flips.push_back(
        Json{{"robot", f.robot}, {"t_s", f.t_s}, {"wrong_s", f.wrong_s}, {"recover_s", orNull(f.recover_s)}});
  const Json doc{{"dataset", dataset},          {"overall", robotJson(scores.overall)},
                 {"robots", std::move(robots)}, {"kidnaps", std::move(kidnaps)},
                 {"flips", std::move(flips)},   {"poses_unmatched", scores.poses_unmatched}};
  out << doc.dump(1) << "\n";  // (NaN and infinity are written as null)
}

}  // namespace natlm::eval
