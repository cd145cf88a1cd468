#pragma once
// The modified edit distance of appendix 8.2: the common, ordered sequence of colour bands of two
// robots that needs the fewest deletions from both. Two versions:
//  - editDistanceReport: the appendix's recurrence (Dist_1 / Dist_2 / Dist_3 with the runs of
//    recently deleted bands alpha/beta and the "-1" that takes a deletion back), under the reading
//    documented in docs/landmarks.md;
//  - BandMatcher::match (matchBands): a clean order-preserving alignment with a colour cost.
#include <functional>
#include <vector>

#include "natlm/landmarks/bands.hpp"

namespace natlm::landmarks {

/// One matched pair: band `a` of the first sequence with band `b` of the second.
struct BandPair {
  int a = 0, b = 0;
  friend bool operator==(const BandPair&, const BandPair&) = default;
};

struct MatchResult {
  double distance = 0.0;       ///< deletions from both sequences (plus colour costs for matchBands)
  std::vector<BandPair> pairs; ///< the common sequence, in order (a and b increasing)
};

struct MatchParams {
  double colour_threshold = 30.0;  ///< two bands are "the same colour" when |dY|+|dU|+|dV| <= this (report's equal())
  double colour_cost = 1.0;        ///< cost of a match at the threshold; scales linearly from 0 for equal colours
  double max_width_ratio = 0.0;    ///< > 1: reject a match whose angular widths differ more than this factor; 0 = off
};

/// The appendix's recurrence (8.2) as documented in docs/landmarks.md: e[i][j] over prefixes,
/// Dist_1 = diagonal (0 when a_i equals b_j, else 2: both deleted), Dist_2 / Dist_3 = delete a_i /
/// b_j (+1), or -1 when the band equals one in the run of recently deleted bands of the other
/// sequence (the deletion is taken back and the two are matched). Ties prefer Dist_1, then Dist_2.
/// Equality is the report's threshold test on the mean colours.
MatchResult editDistanceReport(const std::vector<ColourBand>& a, const std::vector<ColourBand>& b,
                               double colour_threshold = 30.0);

/// Optional geometric gate for a pair (i, j): e.g. "the two bearings intersect in front of both
/// robots". Pairs it rejects can only be deleted.
using PairGate = std::function<bool(int i, int j)>;

/// Clean alignment (documented in docs/landmarks.md): D[i][j] = min(D[i-1][j] + 1, D[i][j-1] + 1,
/// D[i-1][j-1] + m(i, j)), with m = colour_cost * dist / threshold when the colours are within the
/// threshold (and the gate accepts), else 2 (both deleted, which the two +1 steps already cover).
/// Order-preserving by construction. Buffers are reserved and reused.
class BandMatcher {
 public:
  explicit BandMatcher(const MatchParams& params, int max_bands = 128);
  const MatchResult& match(const std::vector<ColourBand>& a, const std::vector<ColourBand>& b,
                           const PairGate& gate = {});
  [[nodiscard]] const MatchParams& params() const { return params_; }

 private:
  MatchParams params_;
  std::vector<double> d_;
  std::vector<unsigned char> step_;
  MatchResult result_;
};

/// Convenience wrapper around BandMatcher (allocates).
MatchResult matchBands(const std::vector<ColourBand>& a, const std::vector<ColourBand>& b,
                       const MatchParams& params = {}, const PairGate& gate = {});

}  // namespace natlm::landmarks
