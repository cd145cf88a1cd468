#pragma once
// Team summary codec: a TeamSummary as a fixed 48-byte little-endian payload, within the league's
// 128-byte limit for a robot's message (the byte buffer the league's UDP channel carries, and the
// payload of the TeamSummary DDS topic). Usable without DDS.
//
// Layout (offset: field, quantisation):
//   0 version (=1)   1 team   2 player   3 flags
//   4 stamp_us int64           12 sequence uint16
//  14 x int16 cm     16 y int16 cm       18 theta uint16 0.01 deg [0, 36000)
//  20 std_x uint16 mm  22 std_y uint16 mm  24 corr_xy int8 (x127)  25 std_theta uint16 0.01 deg
//  27 heading confidence uint8 (/255)      28 n_modes (0..3)
//  29 + 5i: mode i: mean uint16 0.01 deg, kappa uint16 (0.1 units), weight uint8 (/255)
//  44 camera yaw int16 0.01 deg [-18000, 18000]: the head's yaw when the modes' frame was taken (the
//     modes are the camera's centre-heading; 0 with the head straight, and in payloads written
//     before the field was defined, when these bytes were reserved and zero)
//  46 CRC-16/CCITT-FALSE of bytes 0..45
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "natlm/interfaces/representations.hpp"

namespace natlm::team {

inline constexpr std::size_t kTeamSummaryBytes = 48;
inline constexpr std::uint8_t kTeamSummaryVersion = 1;
using TeamSummaryPayload = std::array<std::uint8_t, kTeamSummaryBytes>;

/// Quantises and packs `s` (values outside the wire's range are clamped). Never allocates.
void encodeTeamSummary(const TeamSummary& s, std::span<std::uint8_t, kTeamSummaryBytes> out);
TeamSummaryPayload encodeTeamSummary(const TeamSummary& s);

/// Unpacks `in` into `out`. Returns nullptr on success, else the reason (wrong size, version,
/// checksum, a field outside its wire range). `out` is unspecified after a failure. Any byte
/// string is safe to pass (it is fuzzed: tests/fuzz).
const char* decodeTeamSummary(std::span<const std::uint8_t> in, TeamSummary& out);

/// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF), the payload's checksum.
std::uint16_t crc16(std::span<const std::uint8_t> bytes);

}  // namespace natlm::team
