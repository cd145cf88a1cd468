#pragma once
// A natural logarithm cheap enough for the estimator's per-window loops (the compiler vectorises it;
// std::log it does not without -ffast-math).
#include <bit>
#include <cstdint>

namespace natlm::heading {

/// ln(x) for a positive, finite, normal float: the exponent times ln 2 plus 2 atanh((m - 1) / (m + 1))
/// of the mantissa m in [1, 2) to the t^7 term; absolute error below 2e-5 (tested against std::log).
inline float fastLn(float x) {
  const auto bits = std::bit_cast<std::uint32_t>(x);
  const auto e = static_cast<float>(static_cast<int>(bits >> 23) - 127);
  const float m = std::bit_cast<float>((bits & 0x007fffffU) | 0x3f800000U);
  const float t = (m - 1.0f) / (m + 1.0f), t2 = t * t;
  return e * 0.693147181f + 2.0f * t * (1.0f + t2 * (1.0f / 3.0f + t2 * (0.2f + t2 * (1.0f / 7.0f))));
}

}  // namespace natlm::heading
