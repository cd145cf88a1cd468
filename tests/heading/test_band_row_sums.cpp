// The band's row sums (band_row_sums.hpp): every version equals a direct sum of the rounded values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "natlm/heading/band_row_sums.hpp"

namespace {
using natlm::heading::KernelIsa;

// row[4 (c + 1) + q] as the header defines it, one column at a time.
std::vector<std::int32_t> direct(const std::vector<float>& y, const std::vector<float>& u,
                                 const std::vector<float>& v, const std::vector<std::uint8_t>& ok, int one) {
  const auto cols = y.size();
  std::vector<std::int32_t> row(4 * (cols + 1), 0);
  for (std::size_t c = 0; c < cols; ++c) {
    const std::int32_t q[4] = {
        static_cast<std::int32_t>(std::lround(static_cast<double>(y[c]) * one)) - 128 * one,
        static_cast<std::int32_t>(std::lround(static_cast<double>(u[c]) * one)) - 128 * one,
        static_cast<std::int32_t>(std::lround(static_cast<double>(v[c]) * one)) - 128 * one, ok[c] ? 0 : 1};
    for (int k = 0; k < 4; ++k) row[4 * (c + 1) + k] = row[4 * c + k] + q[k];
  }
  return row;
}

TEST(BandRowSums, EveryVersionEqualsTheDirectSum) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> level(0.0f, 255.0f);
  std::uniform_int_distribution<int> coin(0, 9);
  for (int cols : {0, 1, 3, 7, 8, 9, 15, 16, 17, 31, 100, 320, 1024}) {
    std::vector<float> y(static_cast<std::size_t>(cols)), u(y.size()), v(y.size());
    std::vector<std::uint8_t> ok(y.size());
    for (std::size_t c = 0; c < y.size(); ++c) {
      y[c] = level(rng);
      u[c] = coin(rng) == 0 ? 255.0f : level(rng);  // (the extremes too)
      v[c] = coin(rng) == 0 ? 0.0f : level(rng);
      ok[c] = coin(rng) == 0 ? 0 : 1;
    }
    const int one = 128;
    const auto want = direct(y, u, v, ok, one);
    for (KernelIsa isa : {KernelIsa::kPortable, KernelIsa::kSse2, KernelIsa::kAvx2, KernelIsa::kAvx512}) {
      if (!natlm::heading::bandRowSumsSupported(isa)) continue;
      std::vector<std::int32_t> planes(4 * static_cast<std::size_t>(cols + 4)), row(want.size(), -1);
      natlm::heading::bandRowSums(isa, y.data(), u.data(), v.data(), ok.data(), cols, one, planes.data(),
                                  row.data());
      EXPECT_EQ(row, want) << "cols " << cols << " isa " << static_cast<int>(isa);
    }
  }
}

TEST(BandRowSums, TheVectorVersionRunsWhereTheCpuHasIt) {
  EXPECT_TRUE(natlm::heading::bandRowSumsSupported(KernelIsa::kPortable));
#if defined(__x86_64__) && defined(__GNUC__)
  EXPECT_EQ(natlm::heading::bandRowSumsSupported(KernelIsa::kAvx2), __builtin_cpu_supports("avx2") != 0);
#endif
}

}  // namespace
