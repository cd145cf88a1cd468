#include "natlm/demo/match_runner.hpp"

#include <poll.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "natlm/dds/dds_bus.hpp"
#include "natlm/demo/child_process.hpp"
#include "natlm/demo/robot_process.hpp"

namespace natlm::demo {
namespace {

using Clock = std::chrono::steady_clock;

/// Applies one protocol line of a child (robot_process.hpp) to `r`; `sec` lines go to `live`.
void parseLine(const std::string& line, RobotRun& r,
               std::map<int, std::vector<std::optional<std::string>>>& live, int robots) {
  std::istringstream in(line);
  std::string kind;
  in >> kind;
  if (kind == "ready") {
    r.ready = true;
  } else if (kind == "survey") {
    int robot = 0;
    SurveyReport sr;
    if (in >> robot && robot == r.robot && parseSurveyFields(in, sr)) r.survey = sr;
  } else if (kind == "sec") {
    int sec = 0, robot = 0, hyp = 0;
    double pos = 0, head = 0, conf = 0;
    unsigned long long sent = 0;
    if (!(in >> sec >> robot >> pos >> head >> hyp >> conf >> sent) || robot < 1 || robot > robots) return;
    char buf[128];
    std::snprintf(buf, sizeof buf, "r%d %5.2f m %5.1f deg h%-2d c%.2f tm%-3llu", robot, pos, head, hyp, conf,
                  sent);
    auto& slot = live[sec];
    slot.resize(static_cast<std::size_t>(robots));
    slot[static_cast<std::size_t>(robot - 1)] = buf;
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

void printLive(std::ostream* out, std::map<int, std::vector<std::optional<std::string>>>& live,
               bool flush_all) {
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
  if (!(in >> s.sent >> s.bytes >> s.max_payload >> s.received >> s.rejected >> s.views_sent >> s.teammates_complete >>
        s.views_used >> s.pairs >> s.sightings >> s.landmarks >> s.landmark_median_error_m >> s.landmark_errors >>
        s.ring_coverage >> s.ring_median_error_m >> s.map_crc >> s.digests >> s.wall_s >> s.reject_reasons))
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
  // readers (discovery) covers them. One participant per robot domain, one on the team domain.
  std::vector<std::unique_ptr<dds::DdsBus>> pose_buses;
  for (int r = 1; r <= o.robots; ++r) {
    run.robots[static_cast<std::size_t>(r - 1)].robot = r;
    dds::DdsBusOptions options =
        dds::DdsBusOptions::forProfile(p.local_profile_file, p.local_participant, o.domain_base + r,
                                       {"natlm_sensor_writer", "natlm_sensor_reader"});
    options.topic_qos["natlm/pose"] = poseQos();
    auto bus = std::make_unique<dds::DdsBus>(options);
    RobotRun* rr = &run.robots[static_cast<std::size_t>(r - 1)];
    bus->subscribe<PoseHypotheses>("natlm/pose", [rr](const PoseHypotheses& ph) {
      if (ph.player == rr->robot) ++rr->poses_received;
    });
    pose_buses.push_back(std::move(bus));
  }
  dds::DdsBus team(dds::DdsBusOptions::forProfile(p.team_profile_file, p.team_participant, o.domain_base,
                                                  {"natlm_team_writer", "natlm_team_reader"}));
  team.subscribe<TeamSummary>("natlm/team/summary", [&run](const TeamSummary& s) {
    if (s.player >= 1 && s.player <= run.robots.size()) ++run.robots[s.player - 1u].team_seen_by_parent;
  });

  const auto start = Clock::now();
  std::vector<std::unique_ptr<ChildProcess>> children;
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
    if (!o.use_heading) args.push_back("--no-heading");
    const std::string log =
        (std::filesystem::path(o.run_dir) / ("robot_" + std::to_string(r) + ".log")).string();
    children.push_back(std::make_unique<ChildProcess>(o.exe, args, log));
  }
  // Bounded: a generous wall-clock limit for the whole run.
  const double limit_s = o.speed > 0.0 ? o.seconds / o.speed + 120.0 : 120.0 + 5.0 * o.seconds;
  std::map<int, std::vector<std::optional<std::string>>> live;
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
      for (const auto& l : lines) parseLine(l, run.robots[i], live, o.robots);
      const bool exited = children[i]->poll();
      all_done = all_done && exited && !open;
    }
    for (auto& b : pose_buses) b->poll();
    team.poll();
    printLive(o.live, live, false);
    if (all_done) break;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (stop.load() || elapsed > limit_s) {
      run.interrupted = stop.load();
      run.timed_out = !run.interrupted;
      for (auto& c : children) ::kill(c->pid(), SIGTERM);
      for (auto& c : children) c->stop(2000);
      for (std::size_t i = 0; i < children.size(); ++i) {
        lines.clear();
        children[i]->readLines(lines);
        for (const auto& l : lines) parseLine(l, run.robots[i], live, o.robots);
      }
      break;
    }
  }
  printLive(o.live, live, true);
  for (std::size_t i = 0; i < children.size(); ++i) run.robots[i].exit_code = children[i]->exitCode();
  run.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

}  // namespace natlm::demo
