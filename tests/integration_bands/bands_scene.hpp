#pragma once
// The scene both processes of the integration test see: a flat room generated here (no files),
// two robots at known poses, and the pipeline from bands to a landmark map. Deterministic, so the
// test process can recompute in one process what the two robots computed apart.
#include <cstdint>
#include <vector>

#include "natlm/landmarks/bands.hpp"
#include "natlm/landmarks/bands_message.hpp"
#include "natlm/landmarks/edit_distance.hpp"
#include "natlm/landmarks/landmark_map.hpp"
#include "natlm/landmarks/params.hpp"
#include "natlm/landmarks/synthetic_world.hpp"
#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks::bands_test {

inline constexpr std::uint8_t kTeam = 3;
inline constexpr const char* kTopic = "natlm/team/bands";

inline const FlatWorld& world() {
  static const FlatWorld w = randomFlatWorld(3, 6.5, 5.0, 0);
  return w;
}

/// Player 1 and player 2 look at the same wall from 2.5 m apart (the geometry of test_pipeline).
inline Pose2 poseOf(std::uint8_t player) {
  return player == 1 ? Pose2{-1.0, -1.0, 90.0} : Pose2{1.5, -1.0, 95.0};
}

/// The shipped config, except that a map from one pair of robots keeps landmarks seen once.
inline LandmarksParams params() {
  LandmarksParams p = loadParams(std::string(NATLM_SOURCE_DIR) + "/config/landmarks.yml");
  p.map.min_support = 1;
  return p;
}

/// The bands `player` extracts from its own (noisy, seeded) scan of the room.
inline std::vector<ColourBand> observe(std::uint8_t player, const LandmarksParams& p) {
  FlatCamera cam;
  cam.noise_sigma = 2.0;
  std::uint64_t rng = 1000u + player;
  HorizonScan scan;
  renderFlatScan(world(), cam, poseOf(player), rng, scan);
  BandExtractor ex(p.bands);
  std::vector<ColourBand> bands;
  ex.extract(scan, bands);
  return bands;
}

/// The message `player` sends: its bands at its pose, stamped 1 s + player us.
inline ColourBands messageOf(std::uint8_t player, const LandmarksParams& p) {
  return toMessage(player, kTeam, 1'000'000 + player, poseOf(player), observe(player, p));
}

/// Match, triangulate and fuse (docs/landmarks.md): robot A is always the lower player number,
/// so both robots build the same map from the same two messages.
inline std::vector<Landmark> buildMap(const Pose2& pa, const std::vector<ColourBand>& ba, const Pose2& pb,
                                      const std::vector<ColourBand>& bb, const LandmarksParams& p) {
  BandMatcher matcher(p.matching);
  const PairGate gate = p.use_gate ? triangulationGate(pa, ba, pb, bb, p.triangulation) : PairGate{};
  const MatchResult& m = matcher.match(ba, bb, gate);
  std::vector<Landmark> lms;
  triangulatePairs(pa, ba, pb, bb, m.pairs, p.triangulation, p.use_edges, lms);
  return fuseLandmarks(lms, p.map);
}

/// The map from two messages, as a receiver computes it.
inline std::vector<Landmark> mapFromMessages(const ColourBands& m1, const ColourBands& m2,
                                             const LandmarksParams& p) {
  Pose2 pa, pb;
  std::vector<ColourBand> ba, bb;
  fromMessage(m1.player < m2.player ? m1 : m2, pa, ba);
  fromMessage(m1.player < m2.player ? m2 : m1, pb, bb);
  return buildMap(pa, ba, pb, bb, p);
}

}  // namespace natlm::landmarks::bands_test
