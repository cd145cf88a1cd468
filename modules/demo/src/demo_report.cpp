#include "natlm/demo/demo_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"

namespace natlm::demo {
namespace {

const eval::RobotScores* scoresOf(const RunReport& r, int robot) {
  for (const auto& s : r.scores.robots)
    if (s.robot == robot) return &s;
  return nullptr;
}

std::string recoveries(const eval::RobotScores& s) {
  char buf[64];
  if (s.kidnaps == 0) return "-";
  if (s.recovered == 0) {
    std::snprintf(buf, sizeof buf, "0/%zu", s.kidnaps);
  } else {
    std::snprintf(buf, sizeof buf, "%zu/%zu, %.1f/%.1f s", s.recovered, s.kidnaps, s.recover_median_s,
                  s.recover_max_s);
  }
  return buf;
}

void row(std::ostream& out, const std::string& who, const eval::RobotScores& s, std::uint64_t msgs,
         std::uint64_t bytes, std::uint64_t max_payload, const std::string& dds) {
  char buf[256], half[16];
  // No settled rows (a short or interrupted run): no share to show.
  if (s.settled == 0)
    std::snprintf(half, sizeof half, "-");
  else
    std::snprintf(half, sizeof half, "%.1f", s.correct_half_settled_pct);
  std::snprintf(buf, sizeof buf, "%-8s %8.3f %9.1f %9s %10zu  %-20s %6llu %7llu %5llu  %s\n", who.c_str(),
                s.position_median_m, s.heading_median_deg, half, s.settled, recoveries(s).c_str(),
                static_cast<unsigned long long>(msgs), static_cast<unsigned long long>(bytes),
                static_cast<unsigned long long>(max_payload), dds.c_str());
  out << buf;
}

/// JSON number; non-finite values become null (the reader sees a missing figure, not garbage).
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string orNull(double v) { return v < 0.0 ? "null" : num(v); }

void surveyJson(std::ostream& j, const RunReport& r, const std::string& indent) {
  const SurveyTotals s = surveyTotals(r.run);
  j << indent << "\"ring_distances\": \"" << r.ring_source << "\",\n";
  j << indent << "\"pickup_signal\": " << (r.pickup_signal ? "true" : "false") << ",\n";
  if (s.robots == 0) {
    j << indent << "\"survey\": null,\n";
    return;
  }
  j << indent << "\"survey\": {\"robots\": " << s.robots << ", \"messages\": " << s.messages
    << ", \"bytes\": " << s.bytes << ", \"max_payload_bytes\": " << s.max_payload
    << ", \"received\": " << s.received << ", \"expected\": " << s.expected
    << ", \"complete\": " << (s.complete ? "true" : "false") << ", \"own_chunks\": " << s.own_chunks
    << ", \"resent\": " << s.resent << ", \"digests_sent\": " << s.digests_sent
    << ", \"duplicates\": " << s.duplicates << ", \"rejected\": " << s.rejected
    << ", \"view_pairs\": " << s.map.pairs << ", \"sightings\": " << s.map.sightings
    << ", \"landmarks\": " << s.map.landmarks
    << ", \"landmark_median_error_m\": " << orNull(s.map.landmark_median_error_m)
    << ", \"landmark_errors\": " << s.map.landmark_errors
    << ", \"ring_coverage\": " << num(s.map.ring_coverage)
    << ", \"ring_median_error_m\": " << orNull(s.map.ring_median_error_m)
    << ", \"map_agreed\": " << (s.agreed ? "true" : "false") << ", \"per_robot\": [";
  bool first = true;
  for (const RobotRun& rr : r.run.robots) {
    if (!rr.survey.present) continue;
    const SurveyReport& q = rr.survey;
    j << (first ? "" : ", ") << "{\"robot\": " << rr.robot << ", \"sent\": " << q.sent
      << ", \"bytes\": " << q.bytes << ", \"received\": " << q.received << ", \"rejected\": " << q.rejected
      << ", \"own_chunks\": " << q.own_chunks << ", \"resent\": " << q.resent
      << ", \"digests_sent\": " << q.digests_sent << ", \"rounds\": " << q.rounds
      << ", \"teammates_complete\": " << q.teammates_complete << ", \"digests\": " << q.digests
      << ", \"landmarks\": " << q.landmarks << ", \"map_crc\": " << q.map_crc
      << ", \"wall_s\": " << num(q.wall_s) << "}";
    first = false;
  }
  j << "]},\n";
}

void runJson(std::ostream& j, const RunReport& r, const std::string& indent) {
  const TeamTotals t = teamTotals(r.run);
  surveyJson(j, r, indent);
  for (const RobotRun& rr : r.run.robots)
    if (rr.restarted)
      j << indent << "\"restart\": {\"robot\": " << rr.robot
        << ", \"killed_at_s\": " << orNull(rr.killed_at_s)
        << ", \"resumed_at_s\": " << orNull(rr.resumed_at_s)
        << ", \"recovered_at_s\": " << orNull(rr.recovered_at_s) << ", \"recovery_s\": "
        << (rr.recovered_at_s >= 0.0 && rr.resumed_at_s >= 0.0 ? num(rr.recovered_at_s - rr.resumed_at_s)
                                                               : "null")
        << ", \"map_crc\": " << rr.survey.map_crc << ", \"exit_code\": " << rr.exit_code << "},\n";
  const auto& o = r.scores.overall;
  j << indent << "\"correct_half_pct\": " << num(o.settled > 0 ? o.correct_half_settled_pct : NAN) << ",\n"
    << indent << "\"correct_half_all_rows_pct\": " << num(o.correct_half_pct) << ",\n"
    << indent << "\"median_position_error_m\": " << num(o.position_median_m) << ",\n"
    << indent << "\"p95_position_error_m\": " << num(o.position_p95_m) << ",\n"
    << indent << "\"median_heading_error_deg\": " << num(o.heading_median_deg) << ",\n"
    << indent << "\"kidnaps\": " << o.kidnaps << ",\n"
    << indent << "\"recovered\": " << o.recovered << ",\n"
    << indent << "\"recover_median_s\": " << num(o.recovered ? o.recover_median_s : NAN) << ",\n"
    << indent << "\"recover_max_s\": " << num(o.recovered ? o.recover_max_s : NAN) << ",\n"
    << indent << "\"team_messages\": " << t.messages << ",\n"
    << indent << "\"team_bytes\": " << t.bytes << ",\n"
    << indent << "\"max_team_payload_bytes\": " << t.max_payload << ",\n"
    << indent << "\"team_messages_received\": " << t.received << ",\n"
    << indent << "\"wall_s\": " << num(r.run.wall_s) << ",\n"
    << indent << "\"children_ok\": " << (r.run.allExitedCleanly() ? "true" : "false") << ",\n"
    << indent << "\"robots\": [\n";
  for (std::size_t i = 0; i < r.run.robots.size(); ++i) {
    const RobotRun& rr = r.run.robots[i];
    const eval::RobotScores* s = scoresOf(r, rr.robot);
    j << indent << "  {\"robot\": " << rr.robot << ", \"exit_code\": " << rr.exit_code
      << ", \"frames\": " << rr.frames << ", \"heading_updates\": " << rr.heading_updates
      << ", \"poses_received\": " << rr.poses_received << ", \"team_messages\": " << rr.team_sent
      << ", \"team_bytes\": " << rr.team_bytes << ", \"team_received\": " << rr.team_received
      << ", \"team_seen_by_parent\": " << rr.team_seen_by_parent;
    if (s != nullptr)
      j << ", \"median_position_error_m\": " << num(s->position_median_m)
        << ", \"median_heading_error_deg\": " << num(s->heading_median_deg)
        << ", \"correct_half_pct\": " << num(s->settled > 0 ? s->correct_half_settled_pct : NAN)
        << ", \"kidnaps\": " << s->kidnaps << ", \"recovered\": " << s->recovered;
    j << "}" << (i + 1 < r.run.robots.size() ? "," : "") << "\n";
  }
  j << indent << "]";
}

}  // namespace

std::vector<eval::PoseRecord> readRunPoses(const std::string& run_dir, int robots,
                                           std::vector<std::string>& warnings) {
  std::vector<eval::PoseRecord> all;
  for (int r = 1; r <= robots; ++r) {
    const std::string path =
        (std::filesystem::path(run_dir) / ("poses_r" + std::to_string(r) + ".jsonl")).string();
    if (!std::filesystem::exists(path)) {
      warnings.push_back(path + ": missing (robot " + std::to_string(r) + " wrote no poses)");
      continue;
    }
    eval::PosesFile f = eval::readPoses(path);
    for (auto& e : f.errors) warnings.push_back(e);
    all.insert(all.end(), f.poses.begin(), f.poses.end());
  }
  return all;
}

TeamTotals teamTotals(const MatchRun& run) {
  TeamTotals t;
  for (const auto& r : run.robots) {
    t.messages += r.team_sent;
    t.bytes += r.team_bytes;
    t.max_payload = std::max(t.max_payload, r.team_max_payload);
    t.received += r.team_received;
  }
  return t;
}

SurveyTotals surveyTotals(const MatchRun& run) {
  SurveyTotals t;
  for (const RobotRun& r : run.robots) {
    if (!r.survey.present) continue;
    const SurveyReport& s = r.survey;
    if (t.robots == 0) {
      t.map = s;
      t.agreed = true;
    }
    t.agreed = t.agreed && s.map_crc == t.map.map_crc;
    ++t.robots;
    t.messages += s.sent;
    t.bytes += s.bytes;
    t.max_payload = std::max(t.max_payload, s.max_payload);
    t.received += s.received;
    t.rejected += s.rejected;
    t.own_chunks += s.own_chunks;
    t.resent += s.resent;
    t.digests_sent += s.digests_sent;
    t.duplicates += s.duplicates;
  }
  t.expected = t.robots > 0 ? t.own_chunks * static_cast<std::uint64_t>(t.robots - 1) : 0;
  t.complete = t.robots > 0;
  for (const RobotRun& r : run.robots)
    if (r.survey.present) t.complete = t.complete && r.survey.teammates_complete + 1 == t.robots;
  return t;
}

void printSurvey(std::ostream& out, const MatchRun& run) {
  const SurveyTotals s = surveyTotals(run);
  if (s.robots == 0) return;
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "survey before kick-off (natlm/team/survey): %llu messages sent (%llu view chunks, %llu resent, %llu "
      "digests), %llu B (max %llu B), %llu of %llu chunks received by teammates, %llu rejected; every "
      "teammate's survey complete: %s\n",
      static_cast<unsigned long long>(s.messages), static_cast<unsigned long long>(s.own_chunks),
      static_cast<unsigned long long>(s.resent), static_cast<unsigned long long>(s.digests_sent),
      static_cast<unsigned long long>(s.bytes), static_cast<unsigned long long>(s.max_payload),
      static_cast<unsigned long long>(s.received), static_cast<unsigned long long>(s.expected),
      static_cast<unsigned long long>(s.rejected), s.complete ? "yes" : "NO");
  out << buf;
  const SurveyReport& m = s.map;
  std::snprintf(
      buf, sizeof buf,
      "  map: %d landmarks from %d view pairs (%d sightings); landmark error median %s m (n %d, within 6 m "
      "of both robots)\n  ring distances: coverage %.1f %%, median error %s m against the truth; every "
      "robot has the same map: %s (crc %u, %d robots)\n",
      m.landmarks, m.pairs, m.sightings, orNull(m.landmark_median_error_m).c_str(), m.landmark_errors,
      100.0 * m.ring_coverage, orNull(m.ring_median_error_m).c_str(), s.agreed ? "yes" : "NO", m.map_crc,
      s.robots);
  out << buf;
  for (const RobotRun& r : run.robots)
    if (r.survey.present && r.survey.teammates_complete + 1 < static_cast<int>(run.robots.size()))
      out << "  r" << r.robot << ": only " << r.survey.teammates_complete
          << " teammates' surveys arrived complete\n";
}

void printRestart(std::ostream& out, const MatchRun& run) {
  for (const RobotRun& r : run.robots)
    if (r.restarted) {
      char buf[256];
      std::snprintf(
          buf, sizeof buf,
          "restart: r%d killed at t %.1f s, resumed at t %s s, within 0.5 m and 30 deg at t %s s; its "
          "map crc %u\n",
          r.robot, r.killed_at_s, orNull(r.resumed_at_s).c_str(), orNull(r.recovered_at_s).c_str(),
          static_cast<unsigned>(r.survey.map_crc));
      out << buf;
    }
}

void printRunTable(std::ostream& out, const RunReport& r) {
  out << "\n== " << r.name << " (" << r.run.robots.size() << " robots, " << std::fixed;
  out.precision(1);
  out << r.run.wall_s << " s wall) ==\n";
  out.unsetf(std::ios::fixed);
  out << "robot    pos med m  head med  half %   settled   recoveries (n, med/max) team msgs  bytes  maxB  "
         "poses via DDS\n";
  for (const RobotRun& rr : r.run.robots) {
    const eval::RobotScores* s = scoresOf(r, rr.robot);
    if (s == nullptr) {
      out << "r" << rr.robot << "       (no scored poses)\n";
      continue;
    }
    row(out, "r" + std::to_string(rr.robot), *s, rr.team_sent, rr.team_bytes, rr.team_max_payload,
        std::to_string(rr.poses_received) + "/" + std::to_string(rr.frames) + ", exit " +
            std::to_string(rr.exit_code));
  }
  const TeamTotals t = teamTotals(r.run);
  row(out, "overall", r.scores.overall, t.messages, t.bytes, t.max_payload,
      "team received " + std::to_string(t.received));
  out << "half % = correct half after the first 3 s and outside kidnap recovery windows; recoveries: "
         "recovered/kidnaps, median/max seconds to a 1 s stretch within 0.5 m and 30 deg.\n";
  out << "ring distances: " << r.ring_source << "; the referee's pick-up signal: "
      << (r.pickup_signal ? "given (the filters re-seed at once)"
                          : "withheld (the filters notice kidnaps by themselves)")
      << "\n";
  printSurvey(out, r.run);
  printRestart(out, r.run);
  for (const auto& w : r.warnings) out << "warning: " << w << "\n";
}

void printComparison(std::ostream& out, const RunReport& a, const RunReport& b) {
  const auto& x = a.scores.overall;
  const auto& y = b.scores.overall;
  char buf[160];
  out << "\n== with vs without heading likelihoods (what the heading buys: the mirrored twin) ==\n";
  std::snprintf(buf, sizeof buf, "%-32s %14s %14s\n", "", a.name.c_str(), b.name.c_str());
  out << buf;
  auto line = [&](const char* what, double u, double v, const char* fmt) {
    char su[32], sv[32];
    std::snprintf(su, sizeof su, fmt, u);
    std::snprintf(sv, sizeof sv, fmt, v);
    std::snprintf(buf, sizeof buf, "%-32s %14s %14s\n", what, su, sv);
    out << buf;
  };
  line("median position error m", x.position_median_m, y.position_median_m, "%.3f");
  line("p95 position error m", x.position_p95_m, y.position_p95_m, "%.2f");
  line("median heading error deg", x.heading_median_deg, y.heading_median_deg, "%.1f");
  line("correct half % (settled)", x.correct_half_settled_pct, y.correct_half_settled_pct, "%.1f");
  line("correct half % (all rows)", x.correct_half_pct, y.correct_half_pct, "%.1f");
  line("kidnaps recovered", static_cast<double>(x.recovered), static_cast<double>(y.recovered), "%.0f");
  line("recovery median s", x.recovered ? x.recover_median_s : NAN, y.recovered ? y.recover_median_s : NAN,
       "%.1f");
  line("team messages", static_cast<double>(teamTotals(a.run).messages),
       static_cast<double>(teamTotals(b.run).messages), "%.0f");
}

void writeSummaryJson(const std::string& path, const RunReport& main, const RunReport* other, int seed,
                      double seconds) {
  AtomicFile file(path);  // (renamed into place whole; WriteError naming `path` on failure)
  std::ostream& j = file.stream();
  j << "{\n  \"run\": \"" << main.name << "\",\n  \"seed\": " << seed << ",\n  \"seconds\": " << num(seconds)
    << ",\n";
  runJson(j, main, "  ");
  if (other != nullptr) {
    j << ",\n  \"no_heading\": {\n";
    runJson(j, *other, "    ");
    j << "\n  }";
  }
  j << "\n}\n";
  file.commit();
}

}  // namespace natlm::demo
