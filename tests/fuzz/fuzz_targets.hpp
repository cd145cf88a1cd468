#pragma once
// Fuzz entry points: receiver-side sample verification (bytes -> CDR -> IDL -> C++ -> verify) and
// the team summary decoder. Each returns 0 and aborts (std::abort) when a property breaks, so the
// same functions serve libFuzzer (-DNATLM_FUZZ=ON with clang) and the replay test (any compiler).
#include <cstddef>
#include <cstdint>

namespace natlm::fuzz {

/// data[0] picks the type (HeadingLikelihood, PoseHypotheses, ColourBands, TeamSummary); the rest
/// is taken as its CDR encoding. Property: deserialisation never crashes; a sample that passes
/// verify() has only finite, in-range values.
int verifySample(const std::uint8_t* data, std::size_t size);

/// Property: decoding never crashes; a decoded summary re-encodes to the same bytes.
int teamSummary(const std::uint8_t* data, std::size_t size);

}  // namespace natlm::fuzz
