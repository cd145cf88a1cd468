#include "natlm/demo/demo_report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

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
    std::snprintf(buf, sizeof buf, "%zu/%zu, %.1f/%.1f s", s.recovered, s.kidnaps, s.recover_median_s, s.recover_max_s);
  }
  return buf;
}

void row(std::ostream& out, const std::string& who, const eval::RobotScores& s, std::uint64_t msgs, std::uint64_t bytes,
         std::uint64_t max_payload, const std::string& dds) {
  char buf[256], half[16];
  // No settled rows (a short or interrupted run): no share to show.
  if (s.settled == 0) std::snprintf(half, sizeof half, "-");
  else std::snprintf(half, sizeof half, "%.1f", s.correct_half_settled_pct);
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

void runJson(std::ostream& j, const RunReport& r, const std::string& indent) {
  const TeamTotals t = teamTotals(r.run);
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
        << ", \"correct_half_pct\": " << num(s->settled > 0 ? s->correct_half_settled_pct : NAN) << ", \"kidnaps\": " << s->kidnaps
        << ", \"recovered\": " << s->recovered;
    j << "}" << (i + 1 < r.run.robots.size() ? "," : "") << "\n";
  }
  j << indent << "]";
}

}  // namespace

std::vector<eval::PoseRecord> readRunPoses(const std::string& run_dir, int robots, std::vector<std::string>& warnings) {
  std::vector<eval::PoseRecord> all;
  for (int r = 1; r <= robots; ++r) {
    const std::string path = (std::filesystem::path(run_dir) / ("poses_r" + std::to_string(r) + ".jsonl")).string();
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
        std::to_string(rr.poses_received) + "/" + std::to_string(rr.frames) + ", exit " + std::to_string(rr.exit_code));
  }
  const TeamTotals t = teamTotals(r.run);
  row(out, "overall", r.scores.overall, t.messages, t.bytes, t.max_payload,
      "team received " + std::to_string(t.received));
  out << "half % = correct half after the first 3 s and outside kidnap recovery windows; recoveries: "
         "recovered/kidnaps, median/max seconds to a 1 s stretch within 0.5 m and 30 deg.\n";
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
  line("recovery median s", x.recovered ? x.recover_median_s : NAN, y.recovered ? y.recover_median_s : NAN, "%.1f");
  line("team messages", static_cast<double>(teamTotals(a.run).messages), static_cast<double>(teamTotals(b.run).messages),
       "%.0f");
}

void writeSummaryJson(const std::string& path, const RunReport& main, const RunReport* other, int seed, double seconds) {
  std::ofstream j(path);
  if (!j) throw InputError(path + ": cannot write the summary");
  j << "{\n  \"run\": \"" << main.name << "\",\n  \"seed\": " << seed << ",\n  \"seconds\": " << num(seconds) << ",\n";
  runJson(j, main, "  ");
  if (other != nullptr) {
    j << ",\n  \"no_heading\": {\n";
    runJson(j, *other, "    ");
    j << "\n  }";
  }
  j << "\n}\n";
  if (!j) throw InputError(path + ": write failed");
}

}  // namespace natlm::demo
