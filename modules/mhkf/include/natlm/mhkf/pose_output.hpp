#pragma once
// The filter's set as the PoseHypotheses representation, and candidate poses from it.
#include <span>

#include "natlm/interfaces/representations.hpp"
#include "natlm/mhkf/mhkf.hpp"

namespace natlm::mhkf {

/// The filter's hypotheses, the best() first, then by weight, at most PoseHypotheses::kMax,
/// weights renormalised over those; stamp = the filter's time. team, player and status untouched.
void toPoseHypotheses(const Mhkf& filter, PoseHypotheses& out);

/// Candidate poses (Mhkf::updatePoseCandidates) from a verified PoseHypotheses: each with the larger
/// of its position sigmas and its heading sigma. Returns how many were written to `out`.
int toPoseCandidates(const PoseHypotheses& in, std::span<PoseCandidate> out);

}  // namespace natlm::mhkf
