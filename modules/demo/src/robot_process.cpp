#include "natlm/demo/robot_process.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/dds/dds_bus.hpp"
#include "natlm/demo/robot_firmware.hpp"
#include "natlm/demo/survey.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/landmarks/landmark_map_io.hpp"
#include "natlm/landmarks/params.hpp"
#include "natlm/ring/ring.hpp"
#include "natlm/runtime/host.hpp"
#include "natlm/sim/match.hpp"
#include "natlm/team/team_auth.hpp"
#include "natlm/team/team_summary_codec.hpp"

namespace natlm::demo {
namespace {

using Clock = std::chrono::steady_clock;

/// The survey before kick-off (survey.hpp): the team's landmark map from every robot's views at
/// their start poses. Returns its outcome; writes the `survey` protocol line.
SurveyOutcome survey(const RobotOptions& o, const DemoParams& p, runtime::HostConfig& robot_config,
                     const sim::World& world, const sim::SimParams& sp, const ring::Ring& ring_file,
                     const std::atomic<bool>& stop, std::ostream& lines,
                     std::unique_ptr<SurveyResponder>& responder) {
  // What the robot's camera renders and samples: its heading and sim_source module configs.
  const auto& heading = moduleOf(robot_config, "heading", p.robot_config);
  const auto& source = moduleOf(robot_config, "sim_source", p.robot_config);
  const Config heading_cfg = runtime::loadWithOverrides(heading.config.string(), heading.overrides);
  const Config source_cfg = runtime::loadWithOverrides(source.config.string(), source.overrides);
  const horizon::SamplerParams sampler =
      horizon::loadSamplerParams(Config::load(heading_cfg.path("horizon_config")));
  // Every robot's start: step 0 of the same deterministic match the robots' sim_source plays.
  const sim::MatchResult m = sim::simulateMatch(world, sp, o.robots, std::min(o.seconds, 0.1), o.seed);
  dds::TeamPayloadLinkOptions lo;
  lo.profile_files = {robot_config.team_dds->profile_files.front(), p.survey.profile_file};
  lo.participant_profile = robot_config.team_dds->participant_profile;
  lo.domain_id = o.domain_base;
  lo.writer_profile = p.survey.writer_profile;
  lo.reader_profile = p.survey.reader_profile;
  lo.drop_rate = robot_config.team_dds->drop_rate;  // the team network's simulated loss, survey included
  lo.drop_seed = robot_config.team_dds->drop_seed * 7ULL + 3ULL;
  auto link_owner = std::make_unique<dds::TeamPayloadLink>(lo);
  dds::TeamPayloadLink& link = *link_owner;
  const auto wait = std::chrono::milliseconds(static_cast<long>(p.discovery_timeout_s * 1000.0));
  const auto discovery_start = Clock::now();
  const bool matched = link.waitForMatch(o.robots, wait);  // its own reader and every teammate's
  const double discovery_s = std::chrono::duration<double>(Clock::now() - discovery_start).count();
  SurveyContext sc;
  sc.robot = o.robot;
  sc.robots = o.robots;
  sc.team = robot_config.robot.team;
  sc.seed = o.seed;
  sc.world = &world;
  sc.sim_params = &sp;
  sc.sampler = sampler;
  sc.band_half_px =
      0.5 * (sampler.band_rows - 1) * sampler.row_spacing_px + source_cfg.number("band_margin_px", 0, 100);
  const auto jersey = sim::Colour::rgb(40, 80, 200), shell = sim::Colour::rgb(215, 215, 215);
  for (int j = 1; j <= o.robots; ++j) {
    const sim::SequenceRecord& r = m.rows.at(static_cast<std::size_t>(j - 1));
    if (j == o.robot)
      sc.start_camera = r.camera;
    else
      sc.others.push_back({sim::Occluder::Kind::kRobot, r.x_m, r.y_m, shell, jersey});
    sc.start_xy_m.push_back({r.x_m, r.y_m});
  }
  sc.params = p.survey;
  sc.landmarks = landmarks::loadParams(p.survey.landmarks_config);
  sc.ring_bins = ring_file.bins;
  sc.ring_resolution_deg = ring_file.resolution_deg;
  sc.rejoin = o.rejoin;
  const SurveyOutcome so = runSurvey(sc, link, stop);
  std::cerr << "robot " << o.robot << ": survey after " << discovery_s << " s of discovery "
            << (matched ? "" : "(INCOMPLETE) ") << so.sent << " messages sent (" << so.own_chunks
            << " chunks, " << so.resent << " resent, " << so.digests_sent << " digests; " << so.bytes
            << " B) after waiting " << so.wait_s << " s (" << so.wait_digests
            << " digests) for every teammate to hear it, in " << so.rounds << " rounds, " << so.received
            << " received (" << so.duplicates << " again), " << so.rejected << " rejected ("
            << so.reject_reasons << "), teammates complete " << so.teammates_complete << "/" << o.robots - 1
            << ", " << so.landmarks << " landmarks, ring coverage " << 100.0 * so.ring_coverage
            << " %, map crc " << so.map_crc << ", " << so.wall_s << " s\n";
  writeSurveyLine(lines, o.robot, so);
  if (o.robot == p.heatmap_robot) {
    std::filesystem::create_directories(o.out_dir);
    writeSurveyMapCsv((std::filesystem::path(o.out_dir) / "survey_map.csv").string(), so,
                      ring_file.resolution_deg);
  }
  responder =
      std::make_unique<SurveyResponder>(std::move(link_owner), sc, so);  // for a teammate that rejoins
  return so;
}

/// The match time a rejoining robot takes from its teammates: the stamp of the first teammate's
/// team summary, plus the wall time since at `speed`. Returns seconds (0 when none came in `wait`).
double matchTimeFromTeam(const runtime::HostConfig& config, int robot, double speed,
                         std::chrono::milliseconds wait) {
  dds::configureTeamSummaryAuth(config.team_key.empty()
                                    ? team::demoTeamKey()
                                    : team::loadTeamKey(Config::load(config.team_key.string())),
                                config.robot.team);
  dds::DdsBusOptions options = *config.team_dds;
  options.drop_rate = 0.0;  // (listening only)
  dds::DdsBus bus(options);
  std::int64_t stamp_us = -1;
  Clock::time_point heard{};
  bus.subscribe<TeamSummary>("natlm/team/summary", [&](const TeamSummary& s) {
    if (s.player != robot && stamp_us < 0) {
      stamp_us = s.stamp_us;
      heard = Clock::now();
    }
  });
  const auto end = Clock::now() + wait;
  while (stamp_us < 0 && Clock::now() < end) {
    bus.waitForData(std::chrono::milliseconds(50));
    bus.poll();
  }
  if (stamp_us < 0) return 0.0;
  const double since_s = std::chrono::duration<double>(Clock::now() - heard).count();
  return std::max(
      0.0, static_cast<double>(stamp_us - kStampOffsetUs) * 1e-6 + (speed > 0.0 ? since_s * speed : 0.0));
}

/// The team_summary budget left once the survey's share is taken (survey.max_messages for each
/// robot the budget counts): both kinds of message count against the league's 1200 per team per game.
int summaryBudget(runtime::HostConfig& robot_config, const DemoParams& p) {
  const auto& team = moduleOf(robot_config, "team_summary", p.robot_config);
  const Config budget = Config::load(team.config.string()).section("budget");
  const int total = budget.integer("team_messages_per_game", 1, 100000);
  const int share = surveyBudgetShare(p.survey, budget.integer("robots", 1, 20));
  if (share >= total)
    throw ConfigError(team.config.string() + ": survey.max_messages x budget.robots (" +
                      std::to_string(share) + ") leaves no budget.team_messages_per_game for team summaries");
  return total - share;
}

}  // namespace

int domainBaseFor(long pid) { return 8 + static_cast<int>(pid % 27) * 8; }  // 8..216, + up to 7 robots

int runRobot(const RobotOptions& o, const std::atomic<bool>& stop, std::ostream& lines) {
  if (o.robot < 1 || o.robot > o.robots || o.robots > 7)
    throw InputError("robot must be in 1..robots (<= 7)");
  if (o.domain_base < 0 || o.domain_base + o.robots > 232)
    throw InputError("domain ids must stay within 0..232");
  const DemoParams p = DemoParams::load(o.demo_config);
  const sim::World world = sim::loadWorld(o.world_file);
  const sim::SimParams sp = sim::loadSimParams(o.sim_params);
  const ring::Ring ring_file = ring::loadRing(o.ring);

  RobotRunValues v;
  v.robot = o.robot;
  v.robots = o.robots;
  v.seconds = o.seconds;
  v.seed = o.seed;
  v.world_file = std::filesystem::absolute(o.world_file).string();
  v.sim_params = std::filesystem::absolute(o.sim_params).string();
  v.ring = std::filesystem::absolute(o.ring).string();
  v.use_heading = o.use_heading;
  v.pickup_signal = o.pickup_signal;
  v.domain_base = o.domain_base;
  v.team_drop_rate = o.drop_rate;
  v.camera_on_dds = o.camera_on_dds;
  // A ring that knows distances drives the filter's centre-heading model too (docs/mhkf.md); with
  // ring.distances map the distances are the team's survey map, in a copy of the ring.
  v.filter_ring = p.ring_source == RingSource::kNone || p.ring_source == RingSource::kMap ? "" : v.ring;
  runtime::HostConfig config = robotHostConfig(p, v);
  std::unique_ptr<SurveyResponder> responder;
  if (p.survey.enabled) {
    const SurveyOutcome so = survey(o, p, config, world, sp, ring_file, stop, lines, responder);
    v.team_messages_per_game = summaryBudget(config, p);
    if (!so.map.empty()) {  // the team's landmarks, for relocalisation in the match
      v.landmark_map =
          (std::filesystem::path(o.out_dir) / ("landmark_map_r" + std::to_string(o.robot) + ".csv")).string();
      landmarks::saveLandmarkMap(so.map, v.landmark_map);
    }
    if (p.ring_source == RingSource::kMap) {
      ring::Ring mapped = ring_file;
      mapped.distance_m = so.distance_m;
      v.filter_ring =
          (std::filesystem::path(o.out_dir) / ("ring_map_r" + std::to_string(o.robot) + ".yml")).string();
      ring::saveRing(mapped, v.filter_ring);
    }
    config = robotHostConfig(p, v);
  }
  const double rate_hz_match = sp.match.rate_hz;
  std::size_t first_step = 0;
  if (o.rejoin) {  // restarted mid-match: the match time from the teammates' summaries
    const auto wait = std::chrono::milliseconds(static_cast<long>((p.discovery_timeout_s + 15.0) * 1000.0));
    v.start_s = std::min(matchTimeFromTeam(config, o.robot, o.speed, wait), o.seconds);
    first_step = static_cast<std::size_t>(std::ceil(v.start_s * rate_hz_match - 1e-6));
    v.start_s = static_cast<double>(first_step) / rate_hz_match;
    config = robotHostConfig(p, v);
    std::cerr << "robot " << o.robot << ": rejoins at t = " << v.start_s << " s (the team's match time)\n";
  }
  const double rate_hz = sp.match.rate_hz;
  if (std::fabs(moduleOf(config, "sim_source", p.robot_config).rate_hz - rate_hz) > 1e-9)
    throw ConfigError(p.robot_config + ": the sim_source module must tick at the match rate, " +
                      std::to_string(rate_hz) + " Hz (sim.yml match.rate_hz)");

  // --- start-up: the firmware, every module constructed and connected ---
  runtime::Host host(config);
  std::uint64_t team_sent = 0, team_bytes = 0, team_max_payload = 0, team_received = 0;
  team::TeamSummaryPayload payload{};
  const auto player = static_cast<std::uint8_t>(o.robot);
  host.bus().subscribe<TeamSummary>("natlm/team/summary", [&](const TeamSummary& s) {
    if (s.player != player) {
      ++team_received;  // a teammate's, over DDS
      return;
    }
    // What goes on the wire: the codec's 48 bytes sealed (team_auth.hpp: counter and tag), 72.
    team::encodeTeamSummary(s, payload);
    const std::uint64_t wire = payload.size() + team::kTeamAuthBytes;
    ++team_sent;
    team_bytes += wire;
    team_max_payload = std::max<std::uint64_t>(team_max_payload, wire);
  });
  dds::DdsBus& own = *host.ddsBus();
  dds::DdsBus& team_bus = *host.teamBus();
  own.advertise("natlm/pose", "PoseHypotheses");
  own.advertise("natlm/heading", "HeadingLikelihood");
  team_bus.advertise("natlm/team/summary", "TeamSummary");
  const auto wait = std::chrono::milliseconds(static_cast<long>(p.discovery_timeout_s * 1000.0));
  const auto discovery_start = Clock::now();
  const bool pose_matched = own.waitForMatch("natlm/pose", 1, wait);  // the parent's reader
  // The team writer matches this robot's own reader, its teammates' and the parent's.
  const bool team_matched = team_bus.waitForMatch("natlm/team/summary", o.robots + 1, wait);
  std::cerr << "robot " << o.robot << ": discovery " << (pose_matched ? "complete" : "INCOMPLETE (pose)")
            << ", " << (team_matched ? "complete" : "INCOMPLETE (team)") << " after "
            << std::chrono::duration<double>(Clock::now() - discovery_start).count() << " s\n";
  for (const auto& note : host.wiringNotes()) std::cerr << "robot " << o.robot << ": " << note << "\n";
  lines << "ready " << o.robot << " " << (pose_matched ? 1 : 0) << " " << (team_matched ? 1 : 0) << std::endl;

  // --- the match: the host stepped on the simulated clock, one step per row ---
  const auto start = Clock::now();
  const auto steps = static_cast<std::size_t>(std::llround(o.seconds * rate_hz));
  std::uint64_t frames = 0;
  for (std::size_t k = first_step; k < steps && !stop.load(); ++k) {
    const double t_s = static_cast<double>(k) / rate_hz;
    if (o.speed > 0.0)
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>((t_s - v.start_s) / o.speed)));
    host.step(kStampOffsetUs + std::llround(t_s * 1e6));
    if (responder) responder->serve();  // a teammate that rejoins asks for the survey
    ++frames;
  }
  // Teammates still running: keep receiving their summaries a little.
  const auto linger_end = Clock::now() + std::chrono::milliseconds(static_cast<long>(p.linger_s * 1000.0));
  while (Clock::now() < linger_end && !stop.load()) {
    team_bus.waitForData(std::chrono::milliseconds(20));
    host.bus().poll();
    if (responder) responder->serve();
  }
  // The parent has every pose and likelihood before we go.
  own.waitForAcknowledgments("natlm/pose", wait);
  own.waitForAcknowledgments("natlm/heading", wait);
  if (responder && responder->digestsHeard() > 0)  // (a restarted teammate, or one still short of views)
    std::cerr << "robot " << o.robot << ": answered " << responder->digestsHeard()
              << " digests of teammates lacking views with " << responder->sent()
              << " survey messages (budget " << responder->budget() << ")\n";
  for (const char* topic : {"natlm/heading", "natlm/pose", "natlm/bands", "natlm/pose_candidates"})
    std::cerr << "robot " << o.robot << ": " << topic << " " << host.bus().stats(topic).published
              << " published\n";
  lines << "end " << o.robot << " " << frames << " " << own.stats("natlm/heading").published << " "
        << team_sent << " " << team_bytes << " " << team_max_payload << " " << team_received << " "
        << own.stats("natlm/pose").published << std::endl;
  return 0;
}

}  // namespace natlm::demo
