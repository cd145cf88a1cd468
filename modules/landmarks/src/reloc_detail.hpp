#pragma once
// Internals shared by the candidate generation (relocalisation.cpp) and the verification of pose
// hypotheses (pose_verify.cpp). Not part of the public API.
#include <cmath>
#include <vector>

#include "natlm/core/angles.hpp"
#include "natlm/landmarks/relocalisation.hpp"

namespace natlm::landmarks::detail {

/// One possible identity of an observation: a map landmark and how well its colour agrees
/// (1 for equal colours, falling linearly to 0.5 at the association threshold).
struct Association {
  int landmark = -1;
  double weight = 1.0;
};

/// For every observation, the landmarks of the same kind whose colours (both sides of an edge)
/// are within `params.colour_threshold`, with their weights (x centre_weight for band centres).
std::vector<std::vector<Association>> associate(const std::vector<Observation>& obs, const std::vector<Landmark>& map,
                                                const RelocParams& params);

inline bool insideField(double x, double y, const RelocParams& p) {
  return std::fabs(x) <= p.field_half_length_m + p.field_margin_m &&
         std::fabs(y) <= p.field_half_width_m + p.field_margin_m;
}

inline double bearingDeg(double fx, double fy, double tx, double ty) {
  return wrap360(std::atan2(ty - fy, tx - fx) * kDegPerRad);
}

/// Refines, scores and ranks the clusters (pose_verify.cpp). `heading_prior`: the clusters'
/// headings came from heading hypotheses with error sigma `params.heading_sigma_deg`.
void verifyClusters(const std::vector<Observation>& obs, const std::vector<Landmark>& map,
                    const std::vector<std::vector<Association>>& assoc, const RelocParams& params, bool heading_prior,
                    RelocResult& result);

}  // namespace natlm::landmarks::detail
