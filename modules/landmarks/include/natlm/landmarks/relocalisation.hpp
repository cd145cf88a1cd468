#pragma once
// Relocalisation from known landmarks (source report, appendix 8.1.1 steps 8-9): a robot at an
// unknown pose sees bands again; every pair of observations associated with a pair of landmarks
// gives candidate positions, and the candidates are clustered into weighted pose hypotheses.
//  - heading known (from the heading likelihood's modes): two absolute bearings through two known
//    landmarks are two lines, which meet in one point;
//  - heading unknown: a pair subtends an inscribed angle, so the robot lies on a circle through the
//    two landmarks; two such circles sharing a landmark meet in the robot's position (resection).
#include <vector>

#include "natlm/landmarks/bands.hpp"
#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks {

/// A bearing feature seen by the robot to be located: a band centre or a real band edge.
struct Observation {
  double bearing_deg = 0.0;             ///< relative to the optical axis, CCW (left) +
  FeatureKind kind = FeatureKind::kCentre;
  float y = 0.0f, u = 0.0f, v = 0.0f;   ///< band colour (inner side for an edge)
  float y2 = 0.0f, u2 = 0.0f, v2 = 0.0f;///< colour beyond an edge (= band colour when unknown)
};

/// Observations from one robot's bands: closed bands' centres and, with `edges`, real edges.
void observationsFromBands(const std::vector<ColourBand>& bands, bool edges, std::vector<Observation>& out);

struct HeadingHypothesis {
  double heading_deg = 0.0;  ///< optical-axis heading, field frame
  double weight = 1.0;
};

struct RelocParams {
  double colour_threshold = 30.0;      ///< association: |dY|+|dU|+|dV| <= this between observation and landmark
                                       ///< (each side of an edge); the colour weight falls from 1 to 0.5 at it
  double min_angle_deg = 10.0;         ///< two rays / circles meeting at a smaller angle give no candidate
  double field_half_length_m = 4.5;    ///< candidates must lie inside the field ...
  double field_half_width_m = 3.0;
  double field_margin_m = 0.7;         ///< ... plus this margin
  double cluster_radius_m = 0.3;       ///< candidates within this distance vote for the same cluster
  double cluster_heading_deg = 10.0;   ///< and within this heading difference
  int max_candidates = 4000;           ///< cap on raw candidates (the report saw "from none to 400")
  int max_clusters = 64;
  int min_cluster_votes = 3;           ///< clustering alone: a dominant cluster needs this many candidates
  double dominance_ratio = 1.5;        ///< ... and this times the weight (after verification: score) of the runner-up
  double verify_deg = 3.0;             ///< circle method: the third bearing must agree within this
  double refine_gate_deg = 3.0;        ///< refinement: an observation within this of a landmark's predicted bearing is an inlier
  int refine_iterations = 8;           ///< Gauss-Newton steps of the pose refinement (0 = off)
  double heading_sigma_deg = 3.0;      ///< 1-sigma error of a heading hypothesis (prior of the refinement; 0 = none)
  int heading_samples = 1;             ///< with a heading: rays cast at this many headings, heading_sigma_deg apart
  double inlier_sigma_deg = 0.3;       ///< bearing error of a verified observation (soft score); inlier within 2 sigma
  double centre_weight = 1.0;          ///< weight of band-centre associations against edges (0 = edges only)
  double miss_penalty = 0.0;           ///< score cost of a map landmark predicted in view (within miss_range_m) but unseen
  double miss_range_m = 6.0;
  int min_support = 2;                 ///< map landmarks used: seen by at least this many pairs (landmark_map.hpp)
  int min_inliers = 3;                 ///< a dominant hypothesis explains at least this many observations ...
};

struct PoseCandidate {
  double x_m = 0.0, y_m = 0.0, heading_deg = 0.0;
  double weight = 0.0;  ///< normalised over the returned clusters
  int votes = 0;        ///< raw candidates in the cluster
  int inliers = 0;      ///< observations explained by the refined pose (0 = not refined)
  double score = 0.0;   ///< soft support over all observations after verification (0 = not verified)
};

struct RelocResult {
  int raw_candidates = 0;
  bool dominant = false;                 ///< a dominant cluster was found
  std::vector<PoseCandidate> clusters;   ///< best first; a measurement for the filter
};

/// Relocalises with heading hypotheses (one line intersection per observation pair and landmark pair).
RelocResult relocaliseWithHeading(const std::vector<Observation>& obs, const std::vector<Landmark>& map,
                                  const std::vector<HeadingHypothesis>& headings, const RelocParams& params);

/// Relocalises without a heading (circle intersections of observation triples).
RelocResult relocaliseWithoutHeading(const std::vector<Observation>& obs, const std::vector<Landmark>& map,
                                     const RelocParams& params);

/// Verifies every cluster against all observations (hypothesise and verify): with `heading_prior`
/// (the clusters' headings are hypotheses with error heading_sigma_deg) first the heading offset
/// that explains the most observations, then Gauss-Newton on x, y and heading over the bearing
/// residuals of the observations it explains (nearest associated landmark within a gate narrowing
/// from refine_gate_deg to 2 inlier sigmas), then a soft score: the sum over observations of the
/// colour weight x exp(-e^2 / 2 inlier_sigma^2). Clusters are ranked by score, merged when they
/// refined onto one pose; weights = normalised scores; `dominant` from the score ratio.
void refineClusters(const std::vector<Observation>& obs, const std::vector<Landmark>& map, const RelocParams& params,
                    RelocResult& result, bool heading_prior = false);

/// Weighted clustering of raw candidates (greedy densest-first, then mean-shift refinement within
/// the radius). Exposed for tests.
RelocResult clusterCandidates(const std::vector<PoseCandidate>& raw, const RelocParams& params);

}  // namespace natlm::landmarks
