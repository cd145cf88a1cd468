#pragma once
// The default estimator's hot loop: acc[c] = sum_j line[j] * ring[c + j] for every shift c, in float,
// with hand-vectorised versions for AVX-512 and AVX2+FMA chosen at run time (docs/heading.md, "Cost").
// kSse2 names what every x86-64 CPU runs (the Nao V6's Atom E3845 has SSE4.2 but no AVX): the
// fixed-point kernel has its own SSE2 version, the float kernel and the band's row sums run their
// portable code there (compiled for the x86-64 baseline, SSE2).
// All versions add the terms of one shift in the order j = 0, 1, ..., so the two FMA versions give
// bit-identical results; the portable one (no FMA) differs in the last bits only.
#include <cstdint>
#include <string_view>

namespace natlm::heading {

enum class KernelIsa { kPortable, kSse2, kAvx2, kAvx512 };

/// Shifts computed per pass (12 AVX-512 registers of 16 floats): `acc` must hold n rounded up to a
/// multiple of this, and `ring` must be readable up to that many entries plus `span` past its start.
constexpr int kKernelShiftBlock = 192;
constexpr int roundUpToShiftBlock(int n) {
  return (n + kKernelShiftBlock - 1) / kKernelShiftBlock * kKernelShiftBlock;
}

/// Whether this CPU (and this build) can run the version.
bool kernelIsaSupported(KernelIsa isa);
/// The fastest version this CPU runs.
KernelIsa bestKernelIsa();
std::string_view kernelIsaName(KernelIsa isa);
/// The version named `name` ("portable", "sse2", "avx2", "avx512"); false for any other name.
bool kernelIsaFromName(std::string_view name, KernelIsa& isa);

/// acc[c] = sum_{j < span} line[j] * ring[c + j] for c in [0, n); entries up to
/// roundUpToShiftBlock(n) may be written too. Precondition: kernelIsaSupported(isa).
void correlateShifts(KernelIsa isa, const float* line, int span, const float* ring, int n, float* acc);

/// The same correlation, normalised and summed up in one go (no pass over a stored `acc`):
/// score[c] += max(floor, k * acc[c] * inv[c]) for c in [0, roundUpToShiftBlock(n)), so `inv` and
/// `score` must hold that many entries (those past n get values nobody should read).
void correlateAndAccumulate(KernelIsa isa, const float* line, int span, const float* ring, int n,
                            const float* inv, float k, float floor, float* score);
/// score[c] += k * acc[c] * inv[c] - kl * mi[c], no floor (a part of a line: the estimator's
/// `parts`, whose own sum is not zero, centred on the ring window's mean through mi).
void correlateAndAccumulateLess(KernelIsa isa, const float* line, int span, const float* ring, int n,
                                const float* inv, float k, const float* mi, float kl, float* score);

// Fixed point (`default.fixed_point`): the same correlation with int16 operands and exact int32
// sums, two line samples per multiply-add (vpmaddwd, AVX-512 or AVX2), so twice the
// work per instruction of the float kernel; the sum of a line with zero mean (the estimator's lines
// are) against the ring centred on 128 is the float one to about 1e-4 of its norm (tested).

/// Ring values are stored as round((r - 128) * kRingOne): the whole int16 range for r in [0, 255].
constexpr int kRingOne = 256;
/// Whether the fixed-point version for `isa` runs here (AVX-512 needs the BW extension; SSE2 is
/// every x86-64 CPU's).
bool fixedKernelIsaSupported(KernelIsa isa);
KernelIsa bestFixedKernelIsa();

/// pairs[i] = (q[i], q[i + 1]) as two int16 in one int32 (q[i] in the low half), q the ring in fixed
/// point, for i in [0, count); q[count] counts as 0.
void packRingPairs(const float* ring, int count, std::int32_t* pairs);
/// The line in fixed point, q[j] = round(line[j] * s) for j < span, and q[span] = 0 when span is odd
/// (the kernel reads samples in pairs); s is as large as int16 and an int32 sum against any ring
/// allow for a line whose norm sqrt(sum_j line[j]^2) is at most norm_bound (the caller knows a bound).
/// The line is meant to sum to zero (the estimator's do): what the rounding leaves is taken back
/// evenly (a step from as many values as needed), so that q sums to exactly zero. Returns s, or 0
/// for a line of zeros.
float packLine(const float* line, int span, float norm_bound, std::int16_t* q);
/// packLine of line[j] = weight[j] * (x[j] - mean), computed on the way (the estimator's lines).
float packWeightedLine(const float* weight, const float* x, float mean, int span, float norm_bound,
                       std::int16_t* q);

/// acc[c] = sum_{j < span} lineq[j] * ringq[c + j], exact, for c in [0, n) (whole blocks may be
/// written, as correlateShifts). `ring` points at the pair of the ring entry line sample 0 meets at c = 0.
void correlateFixed(KernelIsa isa, const std::int16_t* line, int span, const std::int32_t* ring, int n,
                    std::int32_t* acc);
/// score[c] += max(floor, k * acc[c] * inv[c]) as correlateAndAccumulate, acc from correlateFixed.
void correlateFixedAndAccumulate(KernelIsa isa, const std::int16_t* line, int span, const std::int32_t* ring,
                                 int n, const float* inv, float k, float floor, float* score);
/// correlateAndAccumulateLess with acc from correlateFixed.
void correlateFixedAndAccumulateLess(KernelIsa isa, const std::int16_t* line, int span,
                                     const std::int32_t* ring, int n, const float* inv, float k,
                                     const float* mi, float kl, float* score);

}  // namespace natlm::heading
