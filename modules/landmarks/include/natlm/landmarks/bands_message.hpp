#pragma once
// The colour bands one robot sees, as the ColourBands message its teammates receive (source
// report, appendix 8.1.1: the stereo method needs the bands of two robots at known poses). The
// landmarks module works with bearings relative to the optical axis; the message carries field
// bearings [0, 360) and the pose, so a receiver needs nothing else. See docs/landmarks-dds.md.
//
// What the message cannot carry, and how it is rebuilt on receipt:
//  - open sides (a band cut by the image border or invalid samples): a side is taken as open when
//    it is the first band's left side, the last band's right side, or when it does not touch its
//    neighbour. This never claims an edge the sender did not see; it forgoes the real edge of a
//    band whose neighbour was dropped as too narrow (triangulatePairs with consistent_edges needs
//    adjacent neighbours on both sides anyway, so its edge landmarks are unchanged).
//  - sample columns: two bands touch when the right bearing of one equals the left bearing of the
//    next (both are the same edge); fromMessage numbers columns so that exactly those touch.
//    first_col / last_col are therefore ordinal, not image columns.
#include <cstdint>
#include <vector>

#include "natlm/interfaces/representations.hpp"
#include "natlm/landmarks/bands.hpp"
#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks {

/// Two bands touch when their shared edge bearings differ by less than this (deg); one sample is
/// ~0.2 deg at the Nao's resolution, and both bearings are the same float on the sender's side.
inline constexpr double kTouchToleranceDeg = 1e-3;

/// The message for `bands` (relative bearings) seen from `pose`. At most ColourBands::kMax bands
/// fit; the first kMax (left to right) are kept, so `n < bands.size()` says how many were dropped.
ColourBands toMessage(std::uint8_t player, std::uint8_t team, std::int64_t stamp_us, const Pose2& pose,
                      const std::vector<ColourBand>& bands);

/// The pose and bands (relative bearings, open sides and touching rebuilt as above) of a message.
/// `bands` is cleared and refilled; its capacity is reserved to kMax once, so a receiver in the
/// frame loop allocates nothing after the first call. Returns false when something was dropped:
/// a band count outside 0..kMax (clamped), or bands with non-finite bearings or colours (skipped).
/// A message that passed verify() always returns true.
bool fromMessage(const ColourBands& msg, Pose2& pose, std::vector<ColourBand>& bands);

}  // namespace natlm::landmarks
