#include "natlm/demo/robot_process.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dds/dds_bus.hpp"
#include "natlm/team/team_summary_codec.hpp"
#include "natlm/demo/demo_params.hpp"
#include "natlm/demo/filter_module.hpp"
#include "natlm/demo/perception_module.hpp"
#include "natlm/demo/survey.hpp"
#include "natlm/landmarks/params.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/mhkf/feature_model.hpp"
#include "natlm/mhkf/track.hpp"
#include "natlm/ring/ring.hpp"
#include "natlm/runtime/hybrid_bus.hpp"
#include "natlm/runtime/plugin_library.hpp"
#include "natlm/sim/match.hpp"

namespace natlm::demo {
namespace {

using Clock = std::chrono::steady_clock;

/// The match as this robot sees it: its rows, per row the features seen since its previous row and
/// the other robots' positions (occluders). Built once at start-up.
struct RobotFeed {
  std::vector<sim::SequenceRecord> rows;
  std::vector<std::vector<mhkf::FieldFeature>> features;  // per row
  std::vector<std::vector<sim::Occluder>> others;         // per row
};

RobotFeed buildFeed(const sim::MatchResult& m, int robot, int robots) {
  RobotFeed f;
  const std::size_t steps = m.rows.size() / static_cast<std::size_t>(robots);
  if (steps * static_cast<std::size_t>(robots) != m.rows.size())
    throw std::runtime_error("match rows are not time-major with every robot per step");
  const auto jersey = sim::Colour::rgb(40, 80, 200), shell = sim::Colour::rgb(215, 215, 215);
  std::size_t next_obs = 0;
  std::vector<const sim::FeatureObservation*> mine;
  for (const auto& o : m.observations)
    if (o.robot == robot) mine.push_back(&o);
  std::stable_sort(mine.begin(), mine.end(), [](auto* a, auto* b) { return a->t_s < b->t_s; });
  for (std::size_t k = 0; k < steps; ++k) {
    const sim::SequenceRecord& r =
        m.rows[k * static_cast<std::size_t>(robots) + static_cast<std::size_t>(robot - 1)];
    if (r.robot != robot) throw std::runtime_error("match rows are not in robot order");
    f.rows.push_back(r);
    auto& feats = f.features.emplace_back();
    while (next_obs < mine.size() && mine[next_obs]->t_s <= r.t_s + 1e-6) {
      const sim::FeatureObservation& o = *mine[next_obs++];
      if (const auto kind = mhkf::parseFeatureKind(o.kind);
          kind && feats.size() < mhkf::kMaxFeaturesPerUpdate)
        feats.push_back({*kind, o.range_m, o.bearing_deg, o.range_sigma_m, o.bearing_sigma_deg});
    }
    auto& occ = f.others.emplace_back();
    for (int j = 1; j <= robots; ++j) {
      if (j == robot) continue;
      const auto& q = m.rows[k * static_cast<std::size_t>(robots) + static_cast<std::size_t>(j - 1)];
      occ.push_back({sim::Occluder::Kind::kRobot, q.x_m, q.y_m, shell, jersey});
    }
  }
  return f;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The team_summary plugin's config with the survey's share
/// taken from the team's message budget (survey.max_messages for each robot the budget counts):
/// both kinds of message count against the league's 1200 per team per game.
Config teamConfig(const std::string& path, const SurveyParams& survey) {
  const std::string original = readText(path);
  const Config budget = Config::fromString(original, path).section("budget");
  const int total = budget.integer("team_messages_per_game", 1, 100000);
  const int share = surveyBudgetShare(survey, budget.integer("robots", 1, 20));
  if (share >= total)
    throw ConfigError(path + ": survey.max_messages x budget.robots (" + std::to_string(share) +
                      ") leaves no budget.team_messages_per_game for team summaries");
  std::istringstream in(original);
  std::string line, text;
  bool budget_replaced = false;
  while (std::getline(in, line)) {
    if (line.rfind("  team_messages_per_game:", 0) == 0) {
      line = "  team_messages_per_game: " + std::to_string(total - share);
      budget_replaced = true;
    }
    text += line + "\n";
  }
  // The survey's share must come off the summaries' budget, or the team would overspend.
  if (share > 0 && !budget_replaced)
    throw ConfigError(path + ": 'budget.team_messages_per_game' must be a line of its own, indented two spaces");
  return Config::fromString(text, path);
}

Config headingConfig(const DemoParams& p, const std::string& ring) {
  std::string y = "%YAML:1.0\n---\nmethod: \"" + p.heading_method +
                  "\"\nring: \"" + std::filesystem::absolute(ring).string() + "\"\nhorizon_config: \"" +
                  p.horizon_config + "\"\nheading_config: \"" + p.heading_config + "\"\n";
  return Config::fromString(y, "demo heading config");
}

}  // namespace

dds::TopicQos poseQos() { return {"natlm_reliable_writer", "natlm_reliable_reader"}; }

int domainBaseFor(long pid) { return 8 + static_cast<int>(pid % 27) * 8; }  // 8..216, + up to 7 robots

int runRobot(const RobotOptions& o, const std::atomic<bool>& stop, std::ostream& lines) {
  if (o.robot < 1 || o.robot > o.robots || o.robots > 7)
    throw InputError("robot must be in 1..robots (<= 7)");
  if (o.domain_base < 0 || o.domain_base + o.robots > 232)
    throw InputError("domain ids must stay within 0..232");
  const DemoParams p = DemoParams::load(o.demo_config);
  const sim::World world = sim::loadWorld(o.world_file);
  const sim::SimParams sp = sim::loadSimParams(o.sim_params);
  const auto player = static_cast<std::uint8_t>(o.robot);

  // --- start-up: everything allocated here ---
  const RobotFeed feed =
      buildFeed(sim::simulateMatch(world, sp, o.robots, o.seconds, o.seed), o.robot, o.robots);
  const horizon::SamplerParams sampler = horizon::loadSamplerParams(Config::load(p.horizon_config));
  const double band_half_px = 0.5 * (sampler.band_rows - 1) * sampler.row_spacing_px + p.band_margin_px;
  const int bins = Config::load(p.heading_config).integer("bins", 8, 3600);
  mhkf::MhkfParams mp = mhkf::loadParams(Config::load(p.filter_config));
  mp.use_heading = o.use_heading;
  const ring::Ring ring_file = ring::loadRing(o.ring);
  const auto wait = std::chrono::milliseconds(static_cast<long>(p.discovery_timeout_s * 1000.0));

  // The survey before kick-off (survey.hpp): the team's landmark map from every robot's views.
  const std::uint8_t team_no = 0;  // the demo team
  if (p.survey.enabled) {
    dds::TeamPayloadLinkOptions lo;
    lo.profile_files = {p.team_profile_file, p.survey.profile_file};
    lo.participant_profile = p.team_participant;
    lo.domain_id = o.domain_base;
    lo.writer_profile = p.survey.writer_profile;
    lo.reader_profile = p.survey.reader_profile;
    dds::TeamPayloadLink link(lo);
    // Its own reader and every teammate's.
    const bool matched = link.waitForMatch(o.robots, wait);
    SurveyContext sc;
    sc.robot = o.robot;
    sc.robots = o.robots;
    sc.team = team_no;
    sc.seed = o.seed;
    sc.world = &world;
    sc.sim_params = &sp;
    sc.sampler = sampler;
    sc.band_half_px = band_half_px;
    sc.start_camera = feed.rows.front().camera;
    sc.others = feed.others.front();
    for (int j = 1, k = 0; j <= o.robots; ++j) {
      if (j == o.robot) {
        sc.start_xy_m.push_back({feed.rows.front().x_m, feed.rows.front().y_m});
      } else {
        const sim::Occluder& q = feed.others.front()[static_cast<std::size_t>(k++)];
        sc.start_xy_m.push_back({q.x_m, q.y_m});
      }
    }
    sc.params = p.survey;
    sc.landmarks = landmarks::loadParams(p.survey.landmarks_config);
    sc.ring_bins = ring_file.bins;
    sc.ring_resolution_deg = ring_file.resolution_deg;
    const SurveyOutcome so = runSurvey(sc, link, stop);
    std::cerr << "robot " << o.robot << ": survey " << (matched ? "" : "(discovery INCOMPLETE) ") << so.sent
              << " chunks sent (" << so.bytes << " B), " << so.received << " received, " << so.rejected
              << " rejected (" << so.reject_reasons << "), teammates complete " << so.teammates_complete << "/"
              << o.robots - 1 << ", " << so.landmarks << " landmarks, ring coverage " << 100.0 * so.ring_coverage
              << " %, map crc " << so.map_crc << ", " << so.wall_s << " s\n";
    writeSurveyLine(lines, o.robot, so);
    if (o.robot == p.heatmap_robot) {
      std::filesystem::create_directories(o.out_dir);
      writeSurveyMapCsv((std::filesystem::path(o.out_dir) / "survey_map.csv").string(), so, ring_file.resolution_deg);
    }
    if (p.ring_source == RingSource::kMap)
      std::cerr << "robot " << o.robot << ": (survey map) " << mhkf::applyRingDistances(mp, so.distance_m) << "\n";
  }
  // A ring that knows distances drives the filter's centre-heading model too (docs/mhkf.md).
  if (p.ring_source != RingSource::kMap)
    std::cerr << "robot " << o.robot << ": " << mhkf::applyRingDistances(mp, ring_file.distance_m) << "\n";

  const auto dirs = runtime::defaultPluginDirs();
  const RobotIdentity identity{team_no, player};
  runtime::LoadedModule heading = runtime::createModule("heading", dirs, headingConfig(p, o.ring), identity);
  runtime::LoadedModule team =
      runtime::createModule("team_summary", dirs, teamConfig(p.team_config, p.survey), identity);
  PerceptionModule perception(world, sp, player, band_half_px,
                              o.seed * 1000003ULL + static_cast<std::uint64_t>(o.robot));
  FilterModule filter(mp, player, bins, p.pickup_signal);

  std::uint64_t team_sent = 0, team_bytes = 0, team_max_payload = 0, team_received = 0, poses = 0;
  team::TeamSummaryPayload payload{};
  // Buses after the modules: destroyed first (their callbacks point into plugin code).
  InProcessBus local;
  dds::DdsBusOptions own_options =
      dds::DdsBusOptions::forProfile(p.local_profile_file, p.local_participant, o.domain_base + o.robot,
                                     {"natlm_sensor_writer", "natlm_sensor_reader"});
  own_options.topic_qos["natlm/pose"] = poseQos();
  dds::DdsBus own(own_options);
  dds::DdsBus team_bus(dds::DdsBusOptions::forProfile(p.team_profile_file, p.team_participant, o.domain_base,
                                                      {"natlm_team_writer", "natlm_team_reader"}));
  runtime::HybridBus bus(local, &own, &team_bus);
  heading.module->connect(bus);
  filter.connect(bus);
  team.module->connect(bus);
  perception.connect(bus);
  bus.subscribe<TeamSummary>("natlm/team/summary", [&](const TeamSummary& s) {
    if (s.player != player) {
      ++team_received;  // a teammate's, over DDS
      return;
    }
    team::encodeTeamSummary(s, payload);  // what goes on the wire: count its bytes
    ++team_sent;
    team_bytes += payload.size();
    team_max_payload = std::max<std::uint64_t>(team_max_payload, payload.size());
  });
  own.advertise("natlm/pose", "PoseHypotheses");
  own.advertise("natlm/heading", "HeadingLikelihood");
  team_bus.advertise("natlm/team/summary", "TeamSummary");
  const auto discovery_start = Clock::now();
  const bool pose_matched = own.waitForMatch("natlm/pose", 1, wait);
  // The team writer matches this robot's own reader, its teammates' and the parent's.
  const bool team_matched = team_bus.waitForMatch("natlm/team/summary", o.robots + 1, wait);
  std::cerr << "robot " << o.robot << ": discovery " << (pose_matched ? "complete" : "INCOMPLETE (pose)")
            << ", " << (team_matched ? "complete" : "INCOMPLETE (team)") << " after "
            << std::chrono::duration<double>(Clock::now() - discovery_start).count() << " s\n";
  lines << "ready " << o.robot << " " << (pose_matched ? 1 : 0) << " " << (team_matched ? 1 : 0) << std::endl;

  std::filesystem::create_directories(o.out_dir);
  std::ofstream pose_out(
      (std::filesystem::path(o.out_dir) / ("poses_r" + std::to_string(o.robot) + ".jsonl")).string());
  std::ofstream heat_out;
  if (o.robot == p.heatmap_robot) {
    heat_out.open(
        (std::filesystem::path(o.out_dir) / ("heading_r" + std::to_string(o.robot) + ".f32")).string(),
        std::ios::binary);
    const auto b = static_cast<std::int32_t>(bins);
    heat_out.write(reinterpret_cast<const char*>(&b), sizeof b);
  }
  bus.subscribe<PoseHypotheses>("natlm/pose", [&](const PoseHypotheses&) { ++poses; });

  // --- the match: nothing allocates from here on ---
  const auto start = Clock::now();
  std::uint64_t frames = 0;
  int last_sec = -1;
  for (std::size_t i = 0; i < feed.rows.size() && !stop.load(); ++i) {
    const sim::SequenceRecord& row = feed.rows[i];
    if (o.speed > 0.0)
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(row.t_s / o.speed)));
    const std::int64_t now_us = kStampOffsetUs + std::llround(row.t_s * 1e6);
    if (i % static_cast<std::size_t>(p.perception_every_n) == 0) {
      static const std::vector<sim::Occluder> kNone;
      perception.setPose(row.camera, row.head_yaw_deg, p.occluders ? feed.others[i] : kNone);
      perception.tick(bus, now_us);
      heading.module->tick(bus, now_us);
    }
    const std::uint64_t headings_before = filter.headingUpdates();
    filter.setInputs({row.odom_dx_m, row.odom_dy_m, row.odom_dtheta_deg}, feed.features[i], row.kidnapped);
    filter.tick(bus, now_us);
    if (i % static_cast<std::size_t>(p.team_every_n) == 0) team.module->tick(bus, now_us);
    bus.poll();
    ++frames;
    mhkf::writePoseLine(pose_out, row.t_s, o.robot, filter.filter());
    if (heat_out && filter.headingUpdates() > headings_before) {
      const float rec[2] = {static_cast<float>(row.t_s), static_cast<float>(row.centre_heading_deg)};
      heat_out.write(reinterpret_cast<const char*>(rec), sizeof rec);
      const auto& hp = filter.lastHeading().p;
      heat_out.write(reinterpret_cast<const char*>(hp.data()),
                     static_cast<std::streamsize>(hp.size() * sizeof(float)));
    }
    const int sec = static_cast<int>(std::floor(row.t_s));
    if (sec != last_sec) {
      last_sec = sec;
      const mhkf::Hypothesis& b = filter.filter().best();
      char buf[160];
      std::snprintf(buf, sizeof buf, "sec %d %d %.3f %.2f %d %.3f %llu", sec, o.robot,
                    std::hypot(b.mean.x() - row.x_m, b.mean.y() - row.y_m),
                    angularDistance(b.headingDeg(), row.heading_deg), filter.filter().size(),
                    static_cast<double>(filter.lastConfidence()), static_cast<unsigned long long>(team_sent));
      lines << buf << std::endl;
    }
  }
  // Teammates still running: keep receiving their summaries a little.
  const auto linger_end = Clock::now() + std::chrono::milliseconds(static_cast<long>(p.linger_s * 1000.0));
  while (Clock::now() < linger_end && !stop.load()) {
    team_bus.waitForData(std::chrono::milliseconds(20));
    bus.poll();
  }
  own.waitForAcknowledgments("natlm/pose", wait);  // the parent has every pose before we go
  lines << "end " << o.robot << " " << frames << " " << filter.headingUpdates() << " " << team_sent << " "
        << team_bytes << " " << team_max_payload << " " << team_received << " " << poses << std::endl;
  return 0;
}

}  // namespace natlm::demo
