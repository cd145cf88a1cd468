#pragma once
// A tiny deterministic match simulator for the filter's tests and benchmark (not the project's
// simulator): robots walking between random waypoints, noisy odometry, symmetric field features in a
// 61-degree field of view with noise and false positives, and the truth centre-heading from the same
// SurroundDistance model the filter uses. Portable random numbers (mt19937_64 + Box-Muller), so
// golden outputs do not depend on the standard library.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "natlm/mhkf/field_model.hpp"
#include "natlm/mhkf/surround_distance.hpp"

namespace natlm::mhkf::testing {

struct SimConfig {
  int robots = 2;
  double duration_s = 15.0;
  double rate_hz = 10.0;
  double speed_m_per_s = 0.25;
  double turn_deg_per_s = 60.0;
  double fov_half_deg = 30.5;
  double max_range_m = 5.0;
  double detect_prob = 0.8;
  double false_prob = 0.05;      ///< per frame: one false feature
  double odom_noise_frac = 0.05; ///< relative odometry noise
  double kidnap_at_s = -1.0;     ///< robot 2 teleported at this time (< 0: never)
  std::uint64_t seed = 7;
};

struct SimRow {
  double t_s = 0.0;
  int robot = 0;
  double odx = 0.0, ody = 0.0, odth_deg = 0.0;
  double x = 0.0, y = 0.0, th_deg = 0.0, centre_deg = 0.0;
};

struct SimObs {
  double t_s = 0.0;
  int robot = 0;
  FeatureKind kind = FeatureKind::kCorner;
  double range_m = 0.0, bearing_deg = 0.0, range_sigma_m = 0.0, bearing_sigma_deg = 0.0;
};

struct SimSequence {
  std::vector<SimRow> rows;
  std::vector<SimObs> obs;
};

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double gaussian();

 private:
  std::mt19937_64 g_;
};

/// The features a robot at (x, y, theta_deg) sees (truth + noise; no false ones).
void observe(const FieldLandmarks& lm, double x, double y, double th_deg, const SimConfig& cfg, Rng& rng, double t_s,
             int robot, std::vector<SimObs>& out);

SimSequence simulate(const SimConfig& cfg, const FieldLandmarks& lm, const SurroundDistance& surround);

/// Writes dataset.yml, sequence.csv, observations.csv into `dir` (created).
void writeDataset(const SimSequence& seq, const std::string& dir);

}  // namespace natlm::mhkf::testing
