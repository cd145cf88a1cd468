#pragma once
// The default estimator's hot loop: acc[c] = sum_j line[j] * ring[c + j] for every shift c, in float,
// with hand-vectorised versions for AVX-512 and AVX2+FMA chosen at run time (docs/heading.md, "Speed").
// All versions add the terms of one shift in the order j = 0, 1, ..., so the two FMA versions give
// bit-identical results; the portable one (no FMA) differs in the last bits only.
#include <string_view>

namespace natlm::heading {

enum class KernelIsa { kPortable, kAvx2, kAvx512 };

/// Shifts computed per pass (12 AVX-512 registers of 16 floats): `acc` must hold n rounded up to a
/// multiple of this, and `ring` must be readable up to that many entries plus `span` past its start.
constexpr int kKernelShiftBlock = 192;
constexpr int roundUpToShiftBlock(int n) { return (n + kKernelShiftBlock - 1) / kKernelShiftBlock * kKernelShiftBlock; }

/// Whether this CPU (and this build) can run the version.
bool kernelIsaSupported(KernelIsa isa);
/// The fastest version this CPU runs.
KernelIsa bestKernelIsa();
std::string_view kernelIsaName(KernelIsa isa);

/// acc[c] = sum_{j < span} line[j] * ring[c + j] for c in [0, roundUpToShiftBlock(n)).
/// Precondition: kernelIsaSupported(isa).
void correlateShifts(KernelIsa isa, const float* line, int span, const float* ring, int n, float* acc);

}  // namespace natlm::heading
