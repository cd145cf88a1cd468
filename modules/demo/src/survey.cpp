// The survey before kick-off (survey.hpp).
#include "natlm/demo/survey.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "natlm/core/angles.hpp"
#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"
#include "natlm/core/median.hpp"
#include "natlm/demo/survey_collector.hpp"
#include "natlm/horizon/frame_from_mat.hpp"
#include "natlm/horizon/horizon_sampler.hpp"
#include "natlm/landmarks/bands.hpp"
#include "natlm/landmarks/survey_map.hpp"
#include "natlm/sim/ground_truth.hpp"
#include "natlm/sim/renderer.hpp"
#include "natlm/team/team_summary_codec.hpp"
#include "survey_rounds.hpp"

namespace natlm::demo {
namespace {

using Clock = std::chrono::steady_clock;

double median(const std::vector<double>& v) { return upperMedian(v, -1.0); }

/// The scan a standing robot sees at `camera` (the band around the kinematic horizon, as the
/// demo's perception renders it; effects drawn with the calibration rules: standing, no blur).
class SurveyEye {
 public:
  SurveyEye(const SurveyContext& ctx, std::uint64_t seed)
      : params_(*ctx.sim_params),
        renderer_(*ctx.world, ctx.sim_params->camera, 8),
        sampler_(ctx.sampler),
        rng_(seed),
        band_half_px_(ctx.band_half_px) {
    renderer_.setOccluders(ctx.others);
    scan_.reserve(ctx.sampler.band_rows, 1024);
  }
  const HorizonScan& look(const sim::RobotPose& camera) {
    const sim::RobotPose pose = sim::withHeight(camera, params_.camera);
    const HorizonLine line = sim::kinematicHorizon(params_.camera, pose, params_.horizon.pitch_sigma_deg,
                                                   params_.horizon.roll_sigma_deg, rng_);
    const int height = params_.camera.intr.height;
    const double lo = std::min(line.v0, line.v1) - band_half_px_ - 1.0;
    const double hi = std::max(line.v0, line.v1) + band_half_px_ + 1.0;
    const int v_min = std::clamp(static_cast<int>(std::floor(lo)), 0, height - 1);
    const int v_max = std::clamp(static_cast<int>(std::ceil(hi)), 0, height - 1);
    const sim::Effects fx = sim::drawEffects(params_.effects, rng_, true);
    const cv::Mat& img = renderer_.renderRows(pose, v_min, v_max, fx, rng_);
    sampler_.sample(horizon::frameFromMat(img, line, params_.camera.intr), scan_);
    return scan_;
  }

 private:
  sim::SimParams params_;
  sim::Renderer renderer_;
  horizon::HorizonSampler sampler_;
  sim::Rng rng_;
  double band_half_px_;
  HorizonScan scan_;
};

std::string reasons(const SurveyCollector& c) {
  std::string s;
  for (const auto& [why, n] : c.rejectedByReason()) {
    std::string w = why;
    std::replace(w.begin(), w.end(), ' ', '_');
    s += (s.empty() ? "" : ",") + w + "=" + std::to_string(n);
  }
  return s.empty() ? "-" : s;
}

/// Errors of the map against the simulator's static world (reporting only; the robots' map
/// never sees them).
void score(const SurveyContext& ctx, const landmarks::SurveyMap& map, SurveyOutcome& out) {
  const sim::StaticWorld truth(*ctx.world);
  const double z = ctx.sim_params->camera.intr.height_m;
  const landmarks::RangeFn range = [&](double x, double y, double b) {
    double hx = 0.0, hy = 0.0;
    if (!truth.hitPoint(x, y, b, z, hx, hy)) return static_cast<double>(INFINITY);
    return std::hypot(hx - x, hy - y);
  };
  // As natlm landmarks eval: sightings within 6 m of both robots, the larger of the two radial errors.
  constexpr double kNearM = 6.0;
  std::vector<double> err;
  for (std::size_t i = 0; i < map.sightings.size(); ++i) {
    const landmarks::Landmark& l = map.sightings[i];
    if (l.range_a_m > kNearM || l.range_b_m > kNearM) continue;
    // From where the two robots really stood (the map was made from the poses they believed).
    landmarks::Pose2 truth_pose[2];
    for (int k = 0; k < 2; ++k) {
      const int pl = map.sighting_players[i][static_cast<std::size_t>(k)];
      truth_pose[k] = map.sighting_poses[i][static_cast<std::size_t>(k)];
      if (pl >= 1 && pl <= static_cast<int>(ctx.start_xy_m.size())) {
        truth_pose[k].x_m = ctx.start_xy_m[static_cast<std::size_t>(pl - 1)][0];
        truth_pose[k].y_m = ctx.start_xy_m[static_cast<std::size_t>(pl - 1)][1];
        // Views before the kick-off pose's were taken on the touch line (runSurvey).
        if (ctx.params.sideline && map.sighting_views[i][static_cast<std::size_t>(k)] < ctx.params.views)
          truth_pose[k].y_m = -0.5 * ctx.world->field.width_m;
      }
    }
    const double e = std::max(landmarks::radialError(range, truth_pose[0], l),
                              landmarks::radialError(range, truth_pose[1], l));
    if (std::isfinite(e)) err.push_back(e);
  }
  out.landmark_errors = static_cast<int>(err.size());
  out.landmark_median_error_m = median(err);
  std::vector<double> ring_err;
  int known = 0;
  for (std::size_t k = 0; k < map.distance_m.size(); ++k) {
    if (!(map.distance_m[k] > 0.0f)) continue;
    ++known;
    const double t = truth.rangeFromCentre(static_cast<double>(k) * ctx.ring_resolution_deg, z);
    if (std::isfinite(t)) ring_err.push_back(std::fabs(map.distance_m[k] - t));
  }
  out.ring_coverage =
      map.distance_m.empty() ? 0.0 : static_cast<double>(known) / static_cast<double>(map.distance_m.size());
  out.ring_median_error_m = median(ring_err);
}

std::uint16_t mapCrc(const std::vector<float>& d) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(2 * d.size());
  for (const float v : d) {
    const auto mm = static_cast<std::uint16_t>(std::clamp(std::lround(v * 1000.0f), 0L, 65535L));
    bytes.push_back(static_cast<std::uint8_t>(mm & 0xFFu));
    bytes.push_back(static_cast<std::uint8_t>(mm >> 8));
  }
  return team::crc16(bytes);
}

}  // namespace

int surveyBudgetShare(const SurveyParams& p, int budget_robots) {
  return p.enabled ? p.max_messages * budget_robots : 0;
}

SurveyOutcome runSurvey(const SurveyContext& ctx, dds::TeamPayloadLink& link, const std::atomic<bool>& stop) {
  const auto start = Clock::now();
  SurveyOutcome out;
  const SurveyParams& sp = ctx.params;
  const auto player = static_cast<std::uint8_t>(ctx.robot);
  sim::Rng belief(ctx.seed * 7919ULL + static_cast<std::uint64_t>(ctx.robot));
  SurveyEye eye(ctx, ctx.seed * 1000033ULL + static_cast<std::uint64_t>(ctx.robot));
  landmarks::BandExtractor extractor(ctx.landmarks.bands);
  std::vector<landmarks::ColourBand> bands;
  SurveyCollector collector(ctx.team, ctx.robots);
  team::SurveyPayload payload{};
  // The poses: where the robot entered the field (an SPL robot walks in from the touch line of its
  // team's side, placed there by hand) and its kick-off pose. Both are known to a few centimetres
  // and about a degree (survey.pose_sigma_*): the placement is, and odometry over the few metres
  // between them adds little.
  std::vector<sim::RobotPose> poses;
  if (sp.sideline) {
    sim::RobotPose side = ctx.start_camera;
    side.y_m = -0.5 * ctx.world->field.width_m;
    poses.push_back(side);
  }
  poses.push_back(ctx.start_camera);
  const int total_views = sp.views * static_cast<int>(poses.size());
  // Every message counts against survey.max_messages; `send` refuses once it is spent.
  auto send = [&](std::span<const std::uint8_t> bytes) {
    if (out.sent >= static_cast<std::uint64_t>(sp.max_messages) || !link.send(ctx.team, player, bytes))
      return false;
    ++out.sent;
    out.bytes += bytes.size();
    out.max_payload = std::max<std::uint64_t>(out.max_payload, bytes.size());
    return true;
  };
  std::uint16_t sequence = 0;
  std::uint64_t own_taken = 0;  // the own chunks in the collector
  // One view's chunks out (whole or not at all, one message kept for a digest); false: no budget.
  auto sendView = [&](std::vector<team::SurveyChunk>& view) {
    if (out.sent + view.size() + 1 > static_cast<std::uint64_t>(sp.max_messages)) return false;
    for (team::SurveyChunk& c : view) {
      c.sequence = sequence++;
      const std::size_t n = team::encodeSurveyChunk(c, payload);
      const std::span<const std::uint8_t> bytes(payload.data(), n);
      if (n > 0 && send(bytes) && collector.acceptOwn(bytes) == nullptr) ++own_taken;
    }
    return true;
  };
  auto sendDigest = [&]() {
    const team::SurveyDigest d = collector.digest(player);
    const std::size_t n = team::encodeSurveyDigest(d, payload);
    if (n == 0 || !send(std::span<const std::uint8_t>(payload.data(), n))) return false;
    ++out.digests_sent;
    return true;
  };
  auto takeWhileRendering = [&](std::uint8_t key, std::span<const std::uint8_t> bytes) {
    collector.accept(key, bytes);
  };
  // The hello: the own digest before rendering, so the teammates hear it while it renders.
  if (!ctx.rejoin) sendDigest();
  std::vector<std::vector<team::SurveyChunk>> own_views;  // by view number, kept for resends
  for (std::size_t p = 0; p < poses.size() && !stop.load(); ++p) {
    const double bx = poses[p].x_m + belief.normal(0.0, sp.pose_sigma_m);
    const double by = poses[p].y_m + belief.normal(0.0, sp.pose_sigma_m);
    const double bh = belief.normal(0.0, sp.pose_sigma_deg);
    for (int k = 0; k < sp.views && !stop.load(); ++k) {
      // Every robot aims view k at the same point, so two robots' views k see the same scene.
      const double phi = 360.0 * k / sp.views;
      const double tx = sp.target_range_m * std::cos(phi * kRadPerDeg),
                   ty = sp.target_range_m * std::sin(phi * kRadPerDeg);
      sim::RobotPose cam = poses[p];
      cam.heading_deg = wrap360(std::atan2(ty - cam.y_m, tx - cam.x_m) * kDegPerRad);
      extractor.extract(eye.look(cam), bands);
      std::vector<team::SurveyChunk>& chunks = own_views.emplace_back();
      const int view = static_cast<int>(p) * sp.views + k;
      const int sent_bands = chunkView(ctx.team, player, view, total_views,
                                       {bx, by, wrap360(cam.heading_deg + bh)}, bands, chunks);
      out.bands_dropped += static_cast<int>(bands.size()) - sent_bands;
      link.poll(takeWhileRendering);
    }
  }
  const auto end = start + std::chrono::milliseconds(static_cast<long>(sp.timeout_s * 1000.0));
  if (!ctx.rejoin) {
    const auto wait_start = Clock::now();
    const std::uint64_t digests_before = out.digests_sent;
    out.wait_rounds = awaitHearing(ctx, link, collector, sendDigest, start + (end - start) * 3 / 4, stop);
    out.wait_s = std::chrono::duration<double>(Clock::now() - wait_start).count();
    out.wait_digests = out.digests_sent - digests_before;
  }
  for (std::vector<team::SurveyChunk>& chunks : own_views) {
    if (ctx.rejoin) {  // the teammates hold these already: only what they lack goes out
      for (team::SurveyChunk& c : chunks) {
        const std::size_t n = team::encodeSurveyChunk(c, payload);
        if (n > 0 && collector.acceptOwn(std::span<const std::uint8_t>(payload.data(), n)) == nullptr)
          ++own_taken;
      }
    } else if (stop.load() || !sendView(chunks)) {
      break;
    }
    out.own_chunks += chunks.size();
    ++out.views_sent;
  }
  // Repair (docs/demo.md, "Loss"): every survey.resend_interval_s a round - resend the own views
  // that a teammate's digest, received since the last resend round, does not list; then send the own
  // digest while this robot lacks something or a teammate still does (settled once it holds every
  // view and every teammate's digest lists every view). A robot stops when it and every teammate
  // are settled, or at survey.timeout_s; the map is built from the views every digest lists, so
  // robots that stop with the same digests agree.
  const auto interval = std::chrono::microseconds(static_cast<long>(sp.resend_interval_s * 1e6));
  std::vector<int> fresh;  // teammates whose digest arrived since the last resend round
  auto take = [&](std::uint8_t key, std::span<const std::uint8_t> bytes) {
    if (collector.accept(key, bytes) == nullptr && team::isSurveyDigest(bytes)) fresh.push_back(key);
  };
  auto teammates = [&](const auto& pred) {
    for (int r = 1; r <= ctx.robots; ++r)
      if (r != ctx.robot && !pred(r)) return false;
    return true;
  };
  // Digests that waited while this robot sent its chunks predate them: not a reason to resend.
  link.poll(take);
  fresh.clear();
  auto next_round = Clock::now() + interval;
  constexpr int kResendCooldownRounds = 3;
  int last_digest_round = -1000;
  std::vector<int> last_resent(own_views.size(), -kResendCooldownRounds);  // round of each view's last resend
  int settled_digests = 0;  // digests sent since this robot settled
  std::uint64_t last_taken = ~std::uint64_t{0};
  int quiet_rounds = 0,
      rounds_unasked = 0;  // rounds without news; settled rounds without an unsettled digest
  while (Clock::now() < end && !stop.load()) {
    if (!roundDue(link, next_round, interval, take)) continue;
    ++out.rounds;
    std::uint64_t need = 0;
    bool reply = false, deaf = false;
    for (const int from : fresh) {
      const std::uint64_t missing = collector.missingAt(from, ctx.robot);
      // A teammate that lists none of the own views may not hear this robot yet (discovery under
      // loss takes seconds): it gets one view every kProbeRounds rounds until it lists one.
      if (missing != 0 && missing == collector.announced(ctx.robot))
        deaf = true;
      else
        need |= missing;
      reply = reply || !collector.settled(from);
    }
    fresh.clear();
    constexpr int kProbeRounds = 3, kMaxResendViews = 6, kDigestReserve = 12;
    // (the probe's view turns, so that the probes a deaf teammate does hear are views it lacks)
    if (deaf && need == 0 && out.rounds % kProbeRounds == 0 && !own_views.empty())
      need = std::uint64_t{1} << ((out.rounds / kProbeRounds) %
                                  std::min<int>(64, static_cast<int>(own_views.size())));
    int resent_views = 0;
    for (int v = 0;
         v < static_cast<int>(own_views.size()) && v < 64 && sp.repair && resent_views < kMaxResendViews;
         ++v) {
      std::vector<team::SurveyChunk>& view = own_views[static_cast<std::size_t>(v)];
      // Resends leave kDigestReserve messages of the budget for digests. A view resent less than
      // kResendCooldownRounds rounds ago waits: a digest that lacks it may have crossed the resend
      // (a teammate digests every round something arrives), and under loss such crossings spent
      // the budget on copies.
      if (((need >> v) & 1u) == 0 ||
          out.rounds - last_resent[static_cast<std::size_t>(v)] < kResendCooldownRounds ||
          out.sent + view.size() + kDigestReserve > static_cast<std::uint64_t>(sp.max_messages))
        continue;
      if (sendView(view)) {
        out.resent += view.size();
        ++resent_views;
        last_resent[static_cast<std::size_t>(v)] = out.rounds;
      }
    }
    const bool settled = collector.holdsEverything(ctx.robots) &&
                         teammates([&](int r) { return collector.digestListsEverything(r, ctx.robots); });
    rounds_unasked = settled && !reply ? rounds_unasked + 1 : 0;
    // Finished: every teammate said it is settled, or none asked for anything for kQuietRounds
    // rounds (a teammate that settled and left may have had both its settled digests lost; one that
    // still lacks something asks every second resend round).
    constexpr int kQuietRounds = 10;
    const bool finished =
        settled && (teammates([&](int r) { return collector.settled(r); }) || rounds_unasked >= kQuietRounds);
    // Unsettled: a digest when something arrived since the last one, else after 2, 4, 8 and 16
    // quiet rounds and then every 20th (a lost digest must not stall the repair, a teammate that
    // is slow to discover must not spend the budget). Settled: two digests, then only in reply to
    // an unsettled one.
    const bool changed = collector.taken() != last_taken;
    quiet_rounds = changed ? 0 : quiet_rounds + 1;
    const bool backoff =
        quiet_rounds == 2 || quiet_rounds == 4 || quiet_rounds == 8 || quiet_rounds % 20 == 16;
    // A reply to a teammate's digest waits kReplyGapRounds rounds after the own last digest: two
    // unsettled robots would otherwise answer each other every round, spending the budget on
    // digests that say nothing new.
    constexpr int kReplyGapRounds = 2;
    const bool reply_due = reply && out.rounds - last_digest_round >= kReplyGapRounds;
    const bool due = settled ? settled_digests < 2 || reply_due : changed || backoff || reply_due;
    if (due) {
      team::SurveyDigest d = collector.digest(player);
      d.settled = settled;
      if (const std::size_t n = team::encodeSurveyDigest(d, payload);
          n > 0 && send(std::span<const std::uint8_t>(payload.data(), n))) {
        ++out.digests_sent;
        last_taken = collector.taken();
        last_digest_round = out.rounds;
        if (settled) ++settled_digests;
      }
    }
    if (finished && settled_digests >= 2) break;
  }
  link.poll(take);
  const team::SurveyDigest own = collector.digest(player);
  out.holding = own;
  out.own_views = own_views;
  out.digests = static_cast<int>(collector.digestsTaken());
  out.received = collector.taken() - own_taken;
  out.duplicates = collector.duplicates();
  out.rejected = collector.rejected();
  out.reject_reasons = reasons(collector);
  for (int r = 1; r <= ctx.robots; ++r)
    if (r != ctx.robot && collector.complete(r)) ++out.teammates_complete;
  const std::vector<landmarks::SurveyView> views = collector.views(&own);
  out.views_used = static_cast<int>(views.size());
  // The field (its carpet) is the keep-out area: nothing on it is surroundings.
  const landmarks::SurveyPairing pairing{sp.max_view_offset,
                                         sp.views,
                                         sp.min_baseline_m,
                                         sp.max_baseline_m,
                                         0.5 * ctx.world->field.length_m + ctx.world->field.border_m,
                                         0.5 * ctx.world->field.width_m + ctx.world->field.border_m};
  const landmarks::SurveyMap map =
      landmarks::buildSurveyMap(views, ctx.landmarks, pairing, ctx.ring_bins, ctx.ring_resolution_deg);
  out.pairs = map.pairs;
  out.sightings = static_cast<int>(map.sightings.size());
  out.landmarks = static_cast<int>(map.landmarks.size());
  out.distance_m = map.distance_m;
  out.map = map.landmarks;
  for (const landmarks::SurveyView& v : views) out.poses.push_back(v.pose);
  out.map_crc = mapCrc(map.distance_m);
  score(ctx, map, out);
  out.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

void writeSurveyMapCsv(const std::string& path, const SurveyOutcome& s, double ring_resolution_deg) {
  AtomicFile file(path);  // (renamed into place whole; WriteError naming `path` on failure)
  std::ostream& f = file.stream();
  f << "kind,a,b,c\n";
  for (const landmarks::Landmark& l : s.map)
    f << "landmark," << l.x_m << "," << l.y_m << "," << l.support << "\n";
  for (const landmarks::Pose2& p : s.poses) f << "pose," << p.x_m << "," << p.y_m << ",0\n";
  for (std::size_t k = 0; k < s.distance_m.size(); ++k)
    if (s.distance_m[k] > 0.0f)
      f << "ring," << static_cast<double>(k) * ring_resolution_deg << "," << s.distance_m[k] << ",0\n";
  file.commit();
}

void writeSurveyLine(std::ostream& out, int robot, const SurveyOutcome& s) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "survey %d %llu %llu %llu %llu %llu %d %d %d %d %d %d %.4f %d %.4f %.4f %u %d %.3f %llu %llu "
                "%llu %llu %d %s",
                robot, static_cast<unsigned long long>(s.sent), static_cast<unsigned long long>(s.bytes),
                static_cast<unsigned long long>(s.max_payload), static_cast<unsigned long long>(s.received),
                static_cast<unsigned long long>(s.rejected), s.views_sent, s.teammates_complete, s.views_used,
                s.pairs, s.sightings, s.landmarks, s.landmark_median_error_m, s.landmark_errors,
                s.ring_coverage, s.ring_median_error_m, static_cast<unsigned>(s.map_crc), s.digests, s.wall_s,
                static_cast<unsigned long long>(s.own_chunks), static_cast<unsigned long long>(s.resent),
                static_cast<unsigned long long>(s.digests_sent),
                static_cast<unsigned long long>(s.duplicates), s.rounds, s.reject_reasons.c_str());
  out << buf << std::endl;
}

}  // namespace natlm::demo
