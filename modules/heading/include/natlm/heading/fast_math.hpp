#pragma once
// A natural logarithm and an exponential cheap enough for the estimator's per-window and per-bin loops
// (the compiler vectorises them; std::log and std::exp it does not without -ffast-math).
#include <algorithm>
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

/// exp(x) for x clamped to [-87, 88] (so the result stays a normal float): x = k ln 2 + r with k an
/// integer and |r| <= ln 2 / 2 (ln 2 in two parts, so r is exact to a few ulp), e^r by its Taylor
/// series to r^7, times 2^k through the exponent bits. Relative error below 5e-7 (tested against
/// std::exp); NaN is not handled.
inline float fastExp(float x) {
  x = std::min(std::max(x, -87.0f), 88.0f);
  constexpr float kRound = 12582912.0f;  // 1.5 * 2^23: adding it rounds to an integer
  const float k = (x * 1.44269504f + kRound) - kRound;
  const float r = (x - k * 0.693359375f) + k * 2.12194440e-4f;
  const float p =
      1.0f +
      r * (1.0f + r * (0.5f + r * (1.0f / 6.0f +
                                   r * (1.0f / 24.0f +
                                        r * (1.0f / 120.0f + r * (1.0f / 720.0f + r * (1.0f / 5040.0f)))))));
  const auto bits = static_cast<std::uint32_t>(static_cast<int>(k) + 127) << 23;
  return p * std::bit_cast<float>(bits);
}

}  // namespace natlm::heading
