// Sequence scoring: position/heading error, correct half, kidnaps and recovery times.
#include "natlm/eval/sequence_scoring.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "natlm/core/angles.hpp"
#include "natlm/core/error.hpp"
#include "stats.hpp"

namespace natlm::eval {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One sequence row of one robot with full truth, and its estimate if any.
struct Row {
  double t_s = 0.0;
  double x = 0.0, y = 0.0, heading = 0.0;  // truth
  double dx = 0.0, dy = 0.0, dth = 0.0;    // odometry since the previous row, robot frame (m, deg)
  bool has_pose = false;
  bool prev_has_truth = false;             // the robot's previous row had truth (kidnap test possible)
  double pos_err = 0.0, head_err = 0.0;
  bool half_ok = false, good = false, settled = false;
};

int signOf(double v) { return (v > 0.0) - (v < 0.0); }

// The earliest time >= kidnap.t_s (and before `until`) from which every row is good for hold_s
// (and on the correct half too, with `half`).
std::optional<double> recoveryStart(const std::vector<Row>& rows, double t_kidnap, double until,
                                    const SequenceParams& p, bool half = false) {
  auto ok = [&](const Row& r) { return r.good && (!half || r.half_ok); };
  std::size_t r = 0;
  while (r < rows.size() && rows[r].t_s < t_kidnap) ++r;
  while (r < rows.size() && rows[r].t_s < until) {
    if (!ok(rows[r])) {
      ++r;
      continue;
    }
    std::size_t q = r;
    while (q < rows.size() && rows[q].t_s < until && ok(rows[q])) {
      if (rows[q].t_s - rows[r].t_s >= p.recovered_hold_s - 1e-6) return rows[r].t_s;
      ++q;
    }
    r = q + 1;  // the stretch broke at q (or the data ended): the next candidate starts after it
  }
  return std::nullopt;
}

RobotScores summarise(int robot, const std::vector<Row>& rows, std::size_t missing,
                      const std::vector<Kidnap>& kidnaps, const std::vector<Flip>& flips) {
  using namespace detail;
  RobotScores s;
  s.robot = robot;
  s.rows = rows.size();
  s.missing = missing;
  std::vector<double> pos, head;
  std::size_t half = 0, settledHalf = 0;
  for (const auto& r : rows) {
    if (!r.has_pose) continue;
    ++s.scored;
    pos.push_back(r.pos_err);
    head.push_back(r.head_err);
    half += r.half_ok;
    if (r.settled) {
      ++s.settled;
      settledHalf += r.half_ok;
    }
  }
  s.position_median_m = median(pos);
  s.position_p95_m = percentile(pos, 0.95);
  s.heading_median_deg = median(head);
  s.heading_p95_deg = percentile(head, 0.95);
  s.correct_half_pct = pct(half, s.scored);
  s.correct_half_settled_pct = pct(settledHalf, s.settled);
  std::vector<double> rec;
  for (const auto& k : kidnaps) {
    if (robot != 0 && k.robot != robot) continue;
    ++s.kidnaps;
    if (k.recover_s) rec.push_back(*k.recover_s);
  }
  for (const auto& f : flips) s.flips += robot == 0 || f.robot == robot;
  s.recovered = rec.size();
  s.recover_median_s = median(rec);
  s.recover_max_s = rec.empty() ? kNaN : *std::max_element(rec.begin(), rec.end());
  return s;
}

}  // namespace

bool onCorrectHalf(double x_true_m, double heading_true_deg, double x_est_m, double heading_est_deg,
                   const SequenceParams& params) {
  if (!(angularDistance(heading_est_deg, heading_true_deg) < params.half_heading_deg)) return false;
  return std::fabs(x_true_m) <= params.half_min_abs_x_m || signOf(x_est_m) == signOf(x_true_m);
}

SequenceScores scoreSequence(const dataset::Dataset& ds, const std::vector<PoseRecord>& poses,
                             const SequenceParams& p) {
  if (ds.sequence.empty())
    throw InputError(ds.root + "/dataset.yml", 0, "sequence", "the dataset has no sequence (or no readable row)");
  SequenceScores out;
  // Poses per robot, sorted by time; `used` marks those joined to a row.
  std::map<int, std::vector<std::size_t>> poseIdx;
  for (std::size_t i = 0; i < poses.size(); ++i) poseIdx[poses[i].robot].push_back(i);
  for (auto& [robot, v] : poseIdx)
    std::stable_sort(v.begin(), v.end(), [&](std::size_t a, std::size_t b) { return poses[a].t_s < poses[b].t_s; });
  std::vector<bool> used(poses.size(), false);
  std::map<int, std::vector<const dataset::SequenceRow*>> seqOf;
  double t0 = kInf;
  for (const auto& r : ds.sequence) {
    seqOf[r.robot].push_back(&r);
    t0 = std::min(t0, r.t_s);
  }
  std::vector<Row> allRows;
  std::size_t allMissing = 0;
  for (auto& [robot, seq] : seqOf) {
    std::stable_sort(seq.begin(), seq.end(), [](const auto* a, const auto* b) { return a->t_s < b->t_s; });
    const auto& pv = poseIdx[robot];
    std::vector<Row> rows;
    std::size_t missing = 0;
    bool prevTruth = false;
    for (const auto* sr : seq) {
      const bool truth = sr->x_m && sr->y_m && sr->heading_deg;
      if (!truth) {
        prevTruth = false;
        continue;
      }
      Row row;
      row.t_s = sr->t_s;
      row.x = *sr->x_m;
      row.y = *sr->y_m;
      row.heading = *sr->heading_deg;
      row.dx = sr->odom_dx_m;
      row.dy = sr->odom_dy_m;
      row.dth = sr->odom_dtheta_deg;
      row.prev_has_truth = prevTruth;
      prevTruth = true;
      // The nearest estimate in time, if within the join tolerance.
      const auto it = std::lower_bound(pv.begin(), pv.end(), sr->t_s - p.join_tolerance_s,
                                       [&](std::size_t i, double t) { return poses[i].t_s < t; });
      for (auto j = it; j != pv.end() && poses[*j].t_s <= sr->t_s + p.join_tolerance_s; ++j) {
        if (used[*j]) continue;
        const PoseRecord& e = poses[*j];
        used[*j] = true;
        row.has_pose = true;
        row.pos_err = std::hypot(e.x_m - row.x, e.y_m - row.y);
        row.head_err = angularDistance(e.heading_deg, row.heading);
        row.half_ok = onCorrectHalf(row.x, row.heading, e.x_m, e.heading_deg, p);
        row.good = row.pos_err < p.recovered_position_m && row.head_err < p.recovered_heading_deg;
        break;
      }
      if (!row.has_pose) ++missing;
      rows.push_back(row);
    }
    // Kidnaps: the truth lands farther than kidnap_jump_m from where the previous truth plus this
    // row's odometry (robot frame, rotated by the previous heading) puts it.
    std::vector<Kidnap> kid;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (!rows[i].prev_has_truth) continue;
      const Row& a = rows[i - 1];
      const double c = std::cos(a.heading * kRadPerDeg), s = std::sin(a.heading * kRadPerDeg);
      const double px = a.x + c * rows[i].dx - s * rows[i].dy, py = a.y + s * rows[i].dx + c * rows[i].dy;
      const double jump = std::hypot(rows[i].x - px, rows[i].y - py);
      // Onto the mirrored pose (-x, -y, heading + 180) of where it would have been: the one kidnap
      // the symmetric features cannot notice.
      const bool mirrored =
          std::hypot(rows[i].x + px, rows[i].y + py) < p.kidnap_jump_m &&
          angularDistance(rows[i].heading, a.heading + rows[i].dth + 180.0) < p.recovered_heading_deg;
      if (jump > p.kidnap_jump_m) kid.push_back({robot, rows[i].t_s, jump, mirrored, std::nullopt});
    }
    // Recovery and the windows excluded from the settled share: [kidnap, recovered) or, never
    // recovered, [kidnap, next kidnap).
    std::vector<std::pair<double, double>> windows;
    for (std::size_t k = 0; k < kid.size(); ++k) {
      const double until = k + 1 < kid.size() ? kid[k + 1].t_s : kInf;
      const auto start = recoveryStart(rows, kid[k].t_s, until, p);
      if (start) kid[k].recover_s = *start - kid[k].t_s;
      windows.emplace_back(kid[k].t_s, start ? *start : until);
    }
    for (auto& r : rows) {
      r.settled = r.t_s >= t0 + p.settle_s;
      for (const auto& [w0, w1] : windows)
        if (r.t_s >= w0 && r.t_s < w1) r.settled = false;
    }
    // Flips: a settled row on the wrong half starts one; it lasts to the last wrong-half row before
    // the next stretch that is good and on the correct half (its recovery, held like a kidnap's).
    std::vector<Flip> flips;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (!rows[i].has_pose || !rows[i].settled || rows[i].half_ok) continue;
      double until = kInf;
      for (const auto& k : kid)
        if (k.t_s > rows[i].t_s) {
          until = k.t_s;
          break;
        }
      Flip f{robot, rows[i].t_s, 0.0, std::nullopt};
      // Recovered: good and on the correct half (a row can be within 0.5 m yet across the line).
      const auto start = recoveryStart(rows, f.t_s, until, p, true);
      if (start) f.recover_s = *start - f.t_s;
      const double end = start ? *start : until;
      std::size_t j = i + 1;
      while (j < rows.size() && rows[j].t_s < end) {
        if (rows[j].has_pose && !rows[j].half_ok) f.wrong_s = rows[j].t_s - f.t_s;
        ++j;
      }
      flips.push_back(f);
      i = j - 1;  // (the loop's ++i continues at j, past this flip: always forward)
    }
    out.robots.push_back(summarise(robot, rows, missing, kid, flips));
    out.kidnaps.insert(out.kidnaps.end(), kid.begin(), kid.end());
    out.flips.insert(out.flips.end(), flips.begin(), flips.end());
    allRows.insert(allRows.end(), rows.begin(), rows.end());
    allMissing += missing;
  }
  out.overall = summarise(0, allRows, allMissing, out.kidnaps, out.flips);
  out.poses_unmatched = static_cast<std::size_t>(std::count(used.begin(), used.end(), false));
  return out;
}

}  // namespace natlm::eval
