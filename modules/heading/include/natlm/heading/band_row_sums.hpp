#pragma once
// The running sums along one row of the horizon band that the default estimator builds its column
// boxes from (horizon_matcher_sampling.cpp): a portable version and an AVX2 one that converts and sums
// eight columns per step. Integers throughout, so every version gives the same values (tested).
#include <cstdint>

#include "natlm/heading/correlation_kernel.hpp"

namespace natlm::heading {

/// row[4 (c + 1) + q] = sum over columns [0, c] of (Y, U, V, invalid)[q], row[0..3] = 0, for c < cols:
/// Y, U, V as round(x * one) - 128 * one (x in [0, 255], `one` a power of two up to 128), invalid 1
/// where ok[c] is 0. `planes` is scratch of 4 * (cols + 4) entries for the portable version.
/// Sums of up to 2^30 are exact (a 64 x 1024 band at one = 128).
void bandRowSums(KernelIsa isa, const float* y, const float* u, const float* v, const std::uint8_t* ok,
                 int cols, int one, std::int32_t* planes, std::int32_t* row);

/// Whether `isa`'s version runs here (kAvx2 and kAvx512 both take the AVX2 one, kSse2 the portable one).
bool bandRowSumsSupported(KernelIsa isa);

}  // namespace natlm::heading
