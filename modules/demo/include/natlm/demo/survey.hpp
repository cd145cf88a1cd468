#pragma once
// The survey before kick-off (docs/demo.md, "The survey"): a robot standing
// at its start (placement) pose, a pose it knows well, turns to `views` headings, each aimed at a
// point every teammate aims at too, extracts the colour bands of each view and, once every
// teammate hears it (a teammate's digest names it; bounded wait), sends them with the pose it
// believes in survey chunks (<= 128 bytes) on natlm/team/survey. It collects its
// teammates' chunks until every teammate's views are complete or the timeout passes (a teammate
// that vanished leaves what it sent), sends a digest of the views it holds complete, collects the
// teammates' digests, then builds the landmark map from the views every digest lists, its own
// after the same encode/decode (landmarks::buildSurveyMap: order-independent, so every robot with
// the same digests has the same map, even if one lost a chunk; SurveyOutcome::map_crc shows it).
//
//   inputs:  the robot's true start camera pose and its teammates' (occluders), the world
//   outputs: SurveyOutcome (counts, the map's ring distances, errors against the sim's truth)
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "natlm/dds/team_payload_link.hpp"
#include "natlm/demo/demo_params.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/landmarks/params.hpp"
#include "natlm/sim/camera_model.hpp"
#include "natlm/sim/scene.hpp"
#include "natlm/sim/sim_config.hpp"
#include "natlm/sim/world.hpp"
#include "natlm/team/survey_codec.hpp"

namespace natlm::demo {

struct SurveyContext {
  int robot = 1, robots = 3;
  std::uint8_t team = 0;
  std::uint64_t seed = 1;
  const sim::World* world = nullptr;
  const sim::SimParams* sim_params = nullptr;
  horizon::SamplerParams sampler;
  double band_half_px = 10.0;         ///< rows either side of the kinematic horizon rendered
  sim::RobotPose start_camera;        ///< the robot's true camera pose at kick-off
  std::vector<sim::Occluder> others;  ///< teammates at their start poses
  std::vector<std::array<double, 2>>
      start_xy_m;  ///< every player's true start position (player - 1), for scoring only
  SurveyParams params;
  bool rejoin = false;  ///< a restarted robot: its views are made again but not sent (the team has them)
  landmarks::LandmarksParams landmarks;
  int ring_bins = 1440;
  double ring_resolution_deg = 0.25;
};

struct SurveyOutcome {
  std::uint64_t sent = 0, bytes = 0, max_payload = 0;  ///< chunks this robot sent, their bytes, the largest
  std::uint64_t received = 0, rejected = 0;            ///< teammates' chunks taken / rejected
  std::string reject_reasons;                          ///< "reason=count,..." ("-" when none)
  int views_sent = 0, bands_dropped = 0;               ///< own views sent; bands beyond the chunk limit
  int teammates_complete = 0;                          ///< teammates whose every view arrived
  int digests = 0;                                     ///< teammates whose digest arrived
  std::uint64_t own_chunks = 0;                        ///< chunks of the own views (each sent once at first)
  std::uint64_t resent = 0, digests_sent = 0;  ///< chunks resent for teammates, digests sent (in `sent`)
  std::uint64_t duplicates = 0;                ///< teammates' chunks that arrived again
  int rounds = 0;                              ///< rounds of repair (survey.resend_interval_s apart)
  int wait_rounds = 0;             ///< rounds before the first chunk, until every teammate heard this robot
  double wait_s = 0.0;             ///< their wall time
  std::uint64_t wait_digests = 0;  ///< digests sent in them (the hello before rendering excluded)
  int views_used = 0, pairs = 0, sightings = 0, landmarks = 0;
  double landmark_median_error_m = -1.0;  ///< sightings within 6 m of both robots, radial error (-1: none)
  int landmark_errors = 0;
  double ring_coverage = 0.0;         ///< share of ring bins with a distance, [0, 1]
  double ring_median_error_m = -1.0;  ///< |map - truth| over the known bins (-1: none)
  std::uint16_t map_crc = 0;          ///< CRC-16 of the ring distances in mm: equal maps, equal CRCs
  double wall_s = 0.0;
  std::vector<float> distance_m;         ///< the map's ring distances (0 = unknown), ring_bins
  std::vector<landmarks::Landmark> map;  ///< the fused landmarks the distances come from
  std::vector<landmarks::Pose2> poses;   ///< the survey poses of every complete view (as believed)
  team::SurveyDigest holding;            ///< what this robot held complete at the end
  std::vector<std::vector<team::SurveyChunk>> own_views;  ///< its views' chunks, for a teammate that rejoins
};

/// Writes the map for the survey plot: `kind,a,b,c` rows - `landmark,x_m,y_m,support`,
/// `pose,x_m,y_m,player`, `ring,bearing_deg,distance_m,0` (known bins only), whole or not at all
/// (AtomicFile). Throws WriteError naming `path`.
void writeSurveyMapCsv(const std::string& path, const SurveyOutcome& s, double ring_resolution_deg);

/// Runs the survey over `link` (created and matched by the caller). Throws on setup errors only;
/// missing teammates are data (teammates_complete).
SurveyOutcome runSurvey(const SurveyContext& ctx, dds::TeamPayloadLink& link, const std::atomic<bool>& stop);

class SurveyCollector;

/// Serves the survey during the match, for a teammate that rejoins (restarted mid-match): every
/// teammate's digest that is not settled gets the own views it lacks resent (at most 6 views per
/// call, within what is left of survey.max_messages) and the own digest (settled) in reply, so the
/// rejoining robot builds the team's map. Never blocks.
class SurveyResponder {
 public:
  SurveyResponder(std::unique_ptr<dds::TeamPayloadLink> link, const SurveyContext& ctx,
                  const SurveyOutcome& done);
  ~SurveyResponder();
  SurveyResponder(const SurveyResponder&) = delete;
  SurveyResponder& operator=(const SurveyResponder&) = delete;
  /// Takes what waits on the link and answers it. Returns the messages sent.
  int serve();
  [[nodiscard]] std::uint64_t sent() const { return sent_; }
  /// Digests of teammates that lacked something (a restarted one, or one whose survey is still
  /// short of views), answered or not.
  [[nodiscard]] std::uint64_t digestsHeard() const { return digests_heard_; }
  [[nodiscard]] std::uint64_t budget() const { return budget_; }

 private:
  std::unique_ptr<dds::TeamPayloadLink> link_;
  std::uint8_t team_, player_;
  int robot_;
  std::uint64_t budget_, sent_ = 0, digests_heard_ = 0;
  std::uint16_t sequence_ = 40000;  // (resends after the survey's own)
  std::vector<std::vector<team::SurveyChunk>> own_views_;
  team::SurveyDigest holding_;
  std::unique_ptr<SurveyCollector> collector_;
};

/// The protocol line of the outcome (robot_process.hpp): `survey <robot> <fields...>`.
void writeSurveyLine(std::ostream& out, int robot, const SurveyOutcome& s);

/// Messages the survey takes from the team budget: max_messages for each robot the budget counts.
int surveyBudgetShare(const SurveyParams& p, int budget_robots);

}  // namespace natlm::demo
