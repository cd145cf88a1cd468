#pragma once
// Portable random draws for `natlm landmarks eval` / `distances` (the standard distributions
// differ between libraries, so the figures would not reproduce across them).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace natlm::landmarks::eval {

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : e_(seed) {}
  double uniform() { return static_cast<double>(e_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  double normal(double sigma) {
    const double u1 = std::max(uniform(), 1e-300), u2 = uniform();
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  std::uint64_t seed() { return e_(); }

 private:
  std::mt19937_64 e_;
};

}  // namespace natlm::landmarks::eval
