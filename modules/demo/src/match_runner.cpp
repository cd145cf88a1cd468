#include "natlm/demo/match_runner.hpp"

#include <poll.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "natlm/core/angles.hpp"
#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dds/dds_bus.hpp"
#include "natlm/demo/child_process.hpp"
#include "natlm/demo/robot_process.hpp"
#include "natlm/runtime/host.hpp"

namespace natlm::demo {
namespace {

using Clock = std::chrono::steady_clock;

/// Applies one protocol line of a child (robot_process.hpp) to `r`.
void parseLine(const std::string& line, RobotRun& r) {
  std::istringstream in(line);
  std::string kind;
  in >> kind;
  if (kind == "ready") {
    r.ready = true;
  } else if (kind == "survey") {
    int robot = 0;
    SurveyReport sr;
    if (in >> robot && robot == r.robot && parseSurveyFields(in, sr)) r.survey = sr;
  } else if (kind == "end") {
    int robot = 0;
    unsigned long long v[7] = {};
    if (in >> robot >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6]) {
      r.ended = true;
      r.frames = v[0];
      r.heading_updates = v[1];
      r.team_sent = v[2];
      r.team_bytes = v[3];
      r.team_max_payload = v[4];
      r.team_received = v[5];
      r.poses_published = v[6];
    }
  }
}

using Live = std::map<int, std::vector<std::optional<std::string>>>;  // per second, per robot

/// What the parent logs of one robot from its DDS samples: poses_r<R>.jsonl (dataset-format.md,
/// "Pose estimates"), the heat map robot's heading_r<R>.f32 (int32 bins, then per likelihood: t_s,
/// true centre-heading, the bins as floats), and its live line per simulated second, scored against
/// the match's truth (the robot itself knows none).
class RobotLog {
 public:
  RobotLog(const MatchRunOptions& o, int robot, bool heat, RobotRun* run)
      : robot_(robot), robots_(o.robots), run_(run) {
    const std::filesystem::path dir(o.run_dir);
    // A run starts its logs afresh; a write that fails throws WriteError naming the file.
    poses_.emplace((dir / ("poses_r" + std::to_string(robot) + ".jsonl")).string(), true);
    if (heat) heat_.emplace((dir / ("heading_r" + std::to_string(robot) + ".f32")).string(), true);
    if (o.truth != nullptr)
      for (const auto& row : o.truth->sequence)
        if (row.robot == robot) truth_[std::llround(row.t_s * 1000.0)] = &row;
  }
  void pose(const PoseHypotheses& p, Live& live) {
    if (p.player != robot_ || p.n == 0) return;
    ++run_->poses_received;
    const double t_s = static_cast<double>(p.stamp_us - kStampOffsetUs) * 1e-6;
    last_t_s_ = t_s;
    const PoseHypothesis& b = p.hypotheses[0];            // the filter's best
    if (run_->restarted && run_->recovered_at_s < 0.0) {  // the restarted process's poses
      if (run_->resumed_at_s < 0.0) run_->resumed_at_s = t_s;
      const dataset::SequenceRow* r = truthAt(t_s);
      if (r != nullptr && r->x_m && r->y_m && r->heading_deg &&
          std::hypot(b.x_m - *r->x_m, b.y_m - *r->y_m) < 0.5 &&
          angularDistance(b.theta_deg, *r->heading_deg) < 30.0)
        run_->recovered_at_s = t_s;
    }
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "{\"t_s\": %.10g, \"robot\": %d, \"x\": %.4f, \"y\": %.4f, \"heading_deg\": %.3f, "
                  "\"hypotheses\": %d, \"weight\": %.4f}\n",
                  t_s, robot_, static_cast<double>(b.x_m), static_cast<double>(b.y_m),
                  static_cast<double>(b.theta_deg), p.n, static_cast<double>(b.weight));
    poses_->write(buf);
    const int sec = static_cast<int>(std::floor(t_s + 1e-9));
    const dataset::SequenceRow* row = truthAt(t_s);
    if (sec == last_sec_ || row == nullptr || !row->x_m || !row->y_m || !row->heading_deg) return;
    last_sec_ = sec;
    std::snprintf(buf, sizeof buf, "r%d %5.2f m %5.1f deg h%-2d c%.2f tm%-3llu", robot_,
                  std::hypot(b.x_m - *row->x_m, b.y_m - *row->y_m),
                  angularDistance(b.theta_deg, *row->heading_deg), p.n, static_cast<double>(confidence_),
                  static_cast<unsigned long long>(run_->team_seen_by_parent));
    auto& slot = live[sec];
    slot.resize(static_cast<std::size_t>(robots_));
    slot[static_cast<std::size_t>(robot_ - 1)] = buf;
  }
  void heading(const HeadingLikelihood& h) {
    if (h.player != robot_) return;
    confidence_ = h.confidence;
    if (!heat_) return;
    auto bytes = [](const void* p, std::size_t n) {
      return std::string_view(static_cast<const char*>(p), n);
    };
    if (!heat_header_) {
      const auto bins = static_cast<std::int32_t>(h.p.size());
      heat_->write(bytes(&bins, sizeof bins));
      heat_header_ = true;
    }
    const double t_s = static_cast<double>(h.stamp_us - kStampOffsetUs) * 1e-6;
    const dataset::SequenceRow* row = truthAt(t_s);
    const float rec[2] = {
        static_cast<float>(t_s),
        static_cast<float>(row != nullptr && row->centre_heading_deg ? *row->centre_heading_deg : -1.0)};
    heat_->write(bytes(rec, sizeof rec));
    heat_->write(bytes(h.p.data(), h.p.size() * sizeof(float)));
  }
  [[nodiscard]] double lastPoseS() const { return last_t_s_; }
  /// Syncs and closes the logs (WriteError naming a file that could not be synced).
  void close() {
    if (poses_) poses_->sync();
    if (heat_) heat_->sync();
    poses_.reset();
    heat_.reset();
  }

 private:
  [[nodiscard]] const dataset::SequenceRow* truthAt(double t_s) const {
    const auto it = truth_.find(std::llround(t_s * 1000.0));
    return it == truth_.end() ? nullptr : it->second;
  }

  int robot_, robots_;
  RobotRun* run_;
  std::optional<AppendFile> poses_, heat_;
  bool heat_header_ = false;
  std::map<long long, const dataset::SequenceRow*> truth_;  // this robot's rows by milliseconds
  float confidence_ = 0.0f;
  int last_sec_ = -1;
  double last_t_s_ = -1.0;
};

void printLive(std::ostream* out, Live& live, bool flush_all) {
  while (!live.empty()) {
    auto it = live.begin();
    bool complete = true;
    for (const auto& s : it->second) complete = complete && s.has_value();
    if (!complete && !flush_all) return;
    if (out) {
      char head[32];
      std::snprintf(head, sizeof head, "t %3d s", it->first);
      *out << head;
      for (const auto& s : it->second) *out << " | " << (s ? *s : std::string("r? (no line)"));
      *out << "\n" << std::flush;
    }
    live.erase(it);
  }
}

}  // namespace

bool parseSurveyFields(std::istream& in, SurveyReport& s) {
  if (!(in >> s.sent >> s.bytes >> s.max_payload >> s.received >> s.rejected >> s.views_sent >>
        s.teammates_complete >> s.views_used >> s.pairs >> s.sightings >> s.landmarks >>
        s.landmark_median_error_m >> s.landmark_errors >> s.ring_coverage >> s.ring_median_error_m >>
        s.map_crc >> s.digests >> s.wall_s >> s.own_chunks >> s.resent >> s.digests_sent >> s.duplicates >>
        s.rounds >> s.reject_reasons))
    return false;
  s.present = true;
  return true;
}

bool MatchRun::allExitedCleanly() const {
  for (const auto& r : robots)
    if (r.exit_code != 0 || !r.ended) return false;
  return !robots.empty() && !interrupted && !timed_out;
}

MatchRun runMatch(const MatchRunOptions& o, const DemoParams& p, const std::atomic<bool>& stop) {
  MatchRun run;
  std::filesystem::create_directories(o.run_dir);
  run.robots.resize(static_cast<std::size_t>(o.robots));
  // The parent's listeners exist before the children start, so the children's wait for matched
  // readers (discovery) covers them. One participant per robot domain (as the robot config's own,
  // reliable natlm/pose and natlm/heading), one on the team domain.
  Live live;
  const runtime::HostConfig robot_config = runtime::HostConfig::load(p.robot_config);
  if (!robot_config.dds || !robot_config.team_dds)
    throw ConfigError(p.robot_config + ": the demo needs the dds and team_dds sections");
  std::vector<std::unique_ptr<RobotLog>> logs;
  std::vector<std::unique_ptr<dds::DdsBus>> pose_buses;
  for (int r = 1; r <= o.robots; ++r) {
    run.robots[static_cast<std::size_t>(r - 1)].robot = r;
    logs.push_back(
        std::make_unique<RobotLog>(o, r, r == p.heatmap_robot, &run.robots[static_cast<std::size_t>(r - 1)]));
    dds::DdsBusOptions options = *robot_config.dds;
    options.domain_id = o.domain_base + r;
    auto bus = std::make_unique<dds::DdsBus>(options);
    RobotLog* log = logs.back().get();
    bus->subscribe<PoseHypotheses>("natlm/pose",
                                   [log, &live](const PoseHypotheses& ph) { log->pose(ph, live); });
    bus->subscribe<HeadingLikelihood>("natlm/heading",
                                      [log](const HeadingLikelihood& h) { log->heading(h); });
    pose_buses.push_back(std::move(bus));
  }
  dds::DdsBusOptions team_options = *robot_config.team_dds;
  team_options.domain_id = o.domain_base;
  dds::DdsBus team(team_options);
  team.subscribe<TeamSummary>("natlm/team/summary", [&run](const TeamSummary& s) {
    if (s.player >= 1 && s.player <= run.robots.size()) ++run.robots[s.player - 1u].team_seen_by_parent;
  });

  const auto start = Clock::now();
  std::vector<std::unique_ptr<ChildProcess>> children;
  std::vector<std::vector<std::string>> child_args;
  for (int r = 1; r <= o.robots; ++r) {
    std::vector<std::string> args = {"demo",          "robot",
                                     "--robot",       std::to_string(r),
                                     "--robots",      std::to_string(o.robots),
                                     "--seconds",     std::to_string(o.seconds),
                                     "--seed",        std::to_string(o.seed),
                                     "--world",       o.world_file,
                                     "--params",      o.sim_params,
                                     "--config",      o.demo_config,
                                     "--ring",        o.ring,
                                     "--out",         o.run_dir,
                                     "--speed",       std::to_string(o.speed),
                                     "--domain-base", std::to_string(o.domain_base)};
    if (o.drop_rate >= 0.0) args.insert(args.end(), {"--drop-rate", std::to_string(o.drop_rate)});
    if (o.camera_on_dds) args.push_back("--camera-on-dds");
    if (!o.use_heading) args.push_back("--no-heading");
    if (!o.pickup_signal) args.push_back("--no-pickup");
    const std::string log =
        (std::filesystem::path(o.run_dir) / ("robot_" + std::to_string(r) + ".log")).string();
    AppendFile(log, true);  // a run starts its logs afresh; a restarted robot appends to its own
    child_args.push_back(args);
    children.push_back(std::make_unique<ChildProcess>(o.exe, args, log));
  }
  bool restart_pending = o.restart_robot >= 1 && o.restart_robot <= o.robots;
  // The killed robot comes back after the team participants' lease (config/dds/team.xml, 10 s): by
  // then its old participants are gone from every teammate's discovery (a Nao reboots in longer).
  constexpr double kRestartDelayS = 11.0;
  double restart_due_s = -1.0;  // wall seconds since the start when the killed robot comes back
  // Bounded: a generous wall-clock limit for the whole run.
  const double limit_s = o.speed > 0.0 ? o.seconds / o.speed + 120.0 : 120.0 + 5.0 * o.seconds;
  std::vector<std::string> lines;
  std::vector<pollfd> fds;
  for (;;) {
    fds.clear();
    for (const auto& c : children)
      if (c->fd() >= 0) fds.push_back({c->fd(), POLLIN, 0});
    if (!fds.empty()) ::poll(fds.data(), fds.size(), 20);
    bool all_done = true;
    for (std::size_t i = 0; i < children.size(); ++i) {
      lines.clear();
      const bool open = children[i]->readLines(lines);
      for (const auto& l : lines) parseLine(l, run.robots[i]);
      const bool exited = children[i]->poll();
      all_done = all_done && exited && !open;
    }
    for (auto& b : pose_buses) b->poll();
    team.poll();
    printLive(o.live, live, false);
    if (restart_pending &&
        logs[static_cast<std::size_t>(o.restart_robot - 1)]->lastPoseS() >= o.restart_at_s) {
      // The robot's process dies (SIGKILL: no goodbye) and is started again with --rejoin.
      const auto i = static_cast<std::size_t>(o.restart_robot - 1);
      restart_pending = false;
      ::kill(children[i]->pid(), SIGKILL);
      children[i]->stop(2000);
      lines.clear();
      children[i]->readLines(lines);
      for (const auto& l : lines) parseLine(l, run.robots[i]);
      RobotRun& rr = run.robots[i];
      rr.restarted = true;
      rr.killed_at_s = logs[i]->lastPoseS();
      rr.ended = false;
      restart_due_s = std::chrono::duration<double>(Clock::now() - start).count() + kRestartDelayS;
      if (o.live) *o.live << "r" << o.restart_robot << " killed at t " << rr.killed_at_s << " s\n";
    }
    if (restart_due_s >= 0.0 &&
        std::chrono::duration<double>(Clock::now() - start).count() >= restart_due_s) {
      const auto i = static_cast<std::size_t>(o.restart_robot - 1);
      restart_due_s = -1.0;
      std::vector<std::string> again = child_args[i];
      again.push_back("--rejoin");
      children[i] = std::make_unique<ChildProcess>(
          o.exe, again,
          (std::filesystem::path(o.run_dir) / ("robot_" + std::to_string(o.restart_robot) + ".log"))
              .string());
      if (o.live) *o.live << "r" << o.restart_robot << " started again\n";
      continue;
    }
    if (all_done && restart_due_s < 0.0) break;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (stop.load() || elapsed > limit_s) {
      run.interrupted = stop.load();
      run.timed_out = !run.interrupted;
      for (auto& c : children) ::kill(c->pid(), SIGTERM);
      for (auto& c : children) c->stop(2000);
      for (std::size_t i = 0; i < children.size(); ++i) {
        lines.clear();
        children[i]->readLines(lines);
        for (const auto& l : lines) parseLine(l, run.robots[i]);
      }
      break;
    }
  }
  for (auto& b : pose_buses) b->poll();
  printLive(o.live, live, true);
  for (auto& l : logs) l->close();
  for (std::size_t i = 0; i < children.size(); ++i) run.robots[i].exit_code = children[i]->exitCode();
  run.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

}  // namespace natlm::demo
