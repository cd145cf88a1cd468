#pragma once
// Counts every allocation through the global operator new, for "the per-frame path allocates
// nothing" tests. It replaces operator new/delete for the whole binary: include it in exactly one
// source file of a test executable of its own.
#include <atomic>
#include <cstdlib>
#include <new>

namespace natlm::testsupport {
inline std::atomic<long> g_allocations{0};
/// Allocations so far in this process.
inline long allocations() { return g_allocations.load(std::memory_order_relaxed); }
}  // namespace natlm::testsupport

void* operator new(std::size_t n) {
  natlm::testsupport::g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// (GCC 12, seeing an inlined delete next to this new, takes free() for a mismatch: it is the pair.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
