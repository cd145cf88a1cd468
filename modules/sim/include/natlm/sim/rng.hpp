#pragma once
// Portable random numbers for the simulator. std::mt19937_64 is fully specified by the standard,
// but the standard distributions are not (std::normal_distribution differs between libraries), so
// the simulator draws only through these functions: same seed, same numbers on every platform.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace natlm::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [lo, hi] (inclusive); hi >= lo.
  int integer(int lo, int hi) {
    const auto span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo + 1);
    return lo + static_cast<int>(engine_() % span);
  }
  /// True with probability p.
  bool chance(double p) { return uniform() < p; }
  /// Standard normal by the Box-Muller transform; the second value of each pair is kept.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  /// Normal clipped to [-limit, limit] (redrawn, not clamped, so the edge is not over-weighted).
  double truncatedNormal(double sigma, double limit) {
    if (sigma <= 0.0) return 0.0;
    for (int i = 0; i < 64; ++i) {
      const double v = sigma * normal();
      if (std::fabs(v) <= limit) return v;
    }
    return 0.0;
  }
  /// A new independent seed derived from this stream (for per-frame / per-robot sub-streams).
  std::uint64_t split() { return engine_() ^ 0x9E3779B97F4A7C15ULL; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace natlm::sim
