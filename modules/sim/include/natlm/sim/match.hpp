#pragma once
// Match simulation (dataset-format.md, "Sequences"): robots walking between waypoints at up to
// 0.3 m/s, sometimes picked up and put elsewhere by the referee (truth jumps, odometry does not),
// odometry with per-robot systematic drift, random noise that grows with motion and foot slips,
// and the framework's symmetric field features (goal posts without identity, centre circle,
// penalty spots, L corners, T junctions) when in the camera's view, with noise, misses and false
// positives. One row per robot per camera frame (30 Hz).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "natlm/sim/camera_model.hpp"
#include "natlm/sim/sim_config.hpp"
#include "natlm/sim/world.hpp"

namespace natlm::sim {

/// One row of sequence.csv plus the camera pose used to render it.
struct SequenceRecord {
  double t_s = 0.0;
  int robot = 1;
  double odom_dx_m = 0.0, odom_dy_m = 0.0, odom_dtheta_deg = 0.0;  ///< since the robot's previous row
  double x_m = 0.0, y_m = 0.0, heading_deg = 0.0, centre_heading_deg = 0.0;  ///< ground truth
  RobotPose camera;           ///< the camera pose (truth plus walking sway of pitch and roll, the head's yaw)
  double head_yaw_deg = 0.0;  ///< the camera's yaw against the body: camera.heading_deg - heading_deg
  bool kidnapped = false;  ///< the referee moved the robot just before this row
};

/// One row of observations.csv.
struct FeatureObservation {
  double t_s = 0.0;
  int robot = 1;
  std::string kind;  ///< goalpost, centre_circle, penalty_spot, corner, t_junction
  double range_m = 0.0, bearing_deg = 0.0, range_sigma_m = 0.0, bearing_sigma_deg = 0.0;
  bool false_positive = false;  ///< written as an extra column (readers ignore it)
};

/// A field feature in the field frame.
struct FieldFeature {
  std::string kind;
  double x_m = 0.0, y_m = 0.0;
};
/// All symmetric features of the field: 4 posts, centre circle, 2 penalty spots, 12 L corners
/// (field, penalty-area and goal-area corners), 10 T junctions (goal line with the penalty- and
/// goal-area lines, halfway line with the touch lines).
std::vector<FieldFeature> fieldFeatures(const FieldSpec& field);

struct MatchResult {
  std::vector<SequenceRecord> rows;  ///< time-major: every robot's row of a step, robot 1 first
  std::vector<FeatureObservation> observations;
  int kidnaps = 0;
};

/// The whole match in memory (deterministic for `seed`); no images.
MatchResult simulateMatch(const World& world, const SimParams& params, int robots, double seconds,
                          std::uint64_t seed);

struct MatchOptions {
  std::uint64_t seed = 1;
  int robots = 3;
  double seconds = 60.0;
  bool images = false;   ///< render an image on the rows (else all five image columns stay empty)
  int image_stride = 1;  ///< with images: every N-th row of each robot
  std::string name = "sim-match";
  std::function<void()> on_step;  ///< called once per time step (progress bars)
};

struct MatchSummary {
  std::size_t rows = 0, observations = 0, images = 0;
  int kidnaps = 0;
};

/// Writes dataset.yml (ring_frames, sequence, observations), ring frames, sequence.csv,
/// observations.csv and, on request, images/r<robot>_<frame>.png.
MatchSummary writeMatchDataset(const World& world, const SimParams& params, const MatchOptions& opt,
                               const std::string& dir);

}  // namespace natlm::sim
