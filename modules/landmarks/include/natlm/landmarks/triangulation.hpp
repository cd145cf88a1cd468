#pragma once
// Triangulation of landmarks from two robots at known poses (source report, appendix 8.1.1 step 7):
// the field bearings of one matched band (robot heading + relative bearing) are two rays whose
// intersection is the landmark. Its covariance follows from the bearing error and the geometry.
#include <array>
#include <optional>
#include <vector>

#include "natlm/landmarks/bands.hpp"
#include "natlm/landmarks/edit_distance.hpp"

namespace natlm::landmarks {

/// A robot pose in the field frame (dataset-format.md conventions).
struct Pose2 {
  double x_m = 0.0, y_m = 0.0;
  double heading_deg = 0.0;  ///< direction of the optical axis, CCW from +x
};

struct TriangulationParams {
  double bearing_sigma_deg = 0.5;           ///< 1-sigma error of one field bearing (pixel + heading error)
  double pose_sigma_m = 0.0;                ///< 1-sigma position error of each robot, added isotropically
  double min_intersection_angle_deg = 5.0;  ///< rays meeting at a smaller angle are ill-conditioned
  double max_range_m = 12.0;                ///< a landmark farther than this from either robot is rejected
  double max_sigma_m = 1.0;                 ///< reject when the larger covariance axis exceeds this (1-sigma)
  bool consistent_edges = true;             ///< edges mode: an edge counts only when the bands on both of
                                            ///< its sides are matched to each other in both views
};

/// Which bearing of a band a landmark point was triangulated from.
enum class FeatureKind : unsigned char { kCentre = 0, kLeftEdge = 1, kRightEdge = 2 };

/// A triangulated landmark point.
struct Landmark {
  double x_m = 0.0, y_m = 0.0;
  std::array<double, 3> cov{};          ///< 2x2 covariance, m^2: xx, xy, yy
  FeatureKind kind = FeatureKind::kCentre;
  float y = 0.0f, u = 0.0f, v = 0.0f;   ///< colour of the band (for an edge: the band on its inner side)
  float y2 = 0.0f, u2 = 0.0f, v2 = 0.0f;///< for an edge: colour beyond it (unknown = the band's colour)
  double range_a_m = 0.0, range_b_m = 0.0;  ///< distances from the two robots
  double intersection_angle_deg = 0.0;
  int band_a = -1, band_b = -1;         ///< source bands in each robot's sequence
  int support = 1;                      ///< sightings fused into this landmark (landmark_map.hpp)
};

enum class TriangulationStatus : unsigned char { kOk, kParallel, kBehind, kTooFar, kTooUncertain };

struct TriangulationResult {
  TriangulationStatus status = TriangulationStatus::kParallel;
  double x_m = 0.0, y_m = 0.0;
  std::array<double, 3> cov{};
  double range_a_m = 0.0, range_b_m = 0.0, intersection_angle_deg = 0.0;
};

/// Intersects the ray from `pa` along field bearing `bearing_a_deg` with the ray from `pb` along
/// `bearing_b_deg`. Covariance: J diag(sigma^2) J^T with dX/dtheta_a = r_a / (d_a x d_b) * d_b and
/// dX/dtheta_b = -r_b / (d_a x d_b) * d_a (d = unit ray directions, r = ranges), plus pose_sigma^2 I.
TriangulationResult triangulateBearings(double pa_x, double pa_y, double bearing_a_deg, double pb_x, double pb_y,
                                        double bearing_b_deg, const TriangulationParams& params);

/// Appends the landmarks of the matched bands of robots A and B. `edges` false: the band centres
/// of bands closed in both views (the report's method). `edges` true: also every band boundary that
/// is a real edge in both views; with `consistent_edges` only edges whose neighbouring bands are
/// matched too (the same colour change seen from both robots, not an occlusion boundary that
/// covers different things), and centres only of bands with two such edges. Ill-conditioned
/// pairs are skipped; returns the number appended.
int triangulatePairs(const Pose2& pose_a, const std::vector<ColourBand>& bands_a, const Pose2& pose_b,
                     const std::vector<ColourBand>& bands_b, const std::vector<BandPair>& pairs,
                     const TriangulationParams& params, bool edges, std::vector<Landmark>& out);

/// A gate for BandMatcher: the band centres' rays from the two poses intersect acceptably.
PairGate triangulationGate(const Pose2& pose_a, const std::vector<ColourBand>& bands_a, const Pose2& pose_b,
                           const std::vector<ColourBand>& bands_b, const TriangulationParams& params);

}  // namespace natlm::landmarks
