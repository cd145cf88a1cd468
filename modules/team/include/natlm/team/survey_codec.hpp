#pragma once
// Survey chunk codec: the colour bands one robot saw in one survey view, with the pose it saw
// them from, as a compact little-endian payload within the league's 128-byte limit for a team
// message (source report, appendix 8.1.1: the stereo method needs two robots' bands from known
// poses). A view's bands are split over as many chunks as needed; each chunk says which view
// and chunk it is, so a receiver knows when a teammate's view is complete. Usable without DDS.
//
// Layout (offset: field, quantisation):
//   0 version (=1)   1 team   2 player   3 n_bands (0..kSurveyBandsPerChunk)
//   4 view   5 views (1..kSurveyMaxViews)   6 chunk   7 chunks (1..kSurveyMaxChunks)
//   8 sequence uint16          10 x int16 cm   12 y int16 cm   14 heading uint16 0.01 deg [0, 36000)
//  16 + 8i: band i: left int16 0.01 deg, right int16 0.01 deg (relative to the view's heading,
//           [-18000, 18000], left >= right, bands left to right without overlap),
//           y, u, v uint8, flags uint8 (bit 0 open left, bit 1 open right, others 0)
//  16 + 8n: CRC-16/CCITT-FALSE of every byte before it (team_summary_codec.hpp's crc16)
// A chunk of n bands is 18 + 8 n bytes: 122 bytes at most.
//
// Survey digest (which views a robot holds complete, so the team can map from the same views):
//   0 kind (=0x81: digest, version 1)   1 team   2 player
//   3 entries (bits 0-6: 0..kSurveyMaxPlayers), bit 7: settled (the sender holds every view of every
//     player and has a digest from every teammate that lists every view)
//   4 + 9i: entry i: player (1..kSurveyMaxPlayers, increasing), complete views bitmask uint64
//           (bit v = view v, little-endian)
//   4 + 9n: CRC-16/CCITT-FALSE of every byte before it.  6 + 9 n bytes: 69 at most.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace natlm::team {

inline constexpr std::uint8_t kSurveyVersion = 1;
inline constexpr int kSurveyBandsPerChunk = 13;
/// Bands per chunk that leave room for the team channel's authentication (team_auth.hpp, 24 bytes)
/// within the league's 128: 18 + 8 x 10 + 24 = 122.
inline constexpr int kSurveyAuthBandsPerChunk = 10;
inline constexpr int kSurveyMaxViews = 64;
inline constexpr int kSurveyMaxChunks = 8;
inline constexpr std::size_t kSurveyHeaderBytes = 16;
inline constexpr std::size_t kSurveyBandBytes = 8;
inline constexpr std::size_t kSurveyMaxBytes =
    kSurveyHeaderBytes + kSurveyBandBytes * kSurveyBandsPerChunk + 2;
using SurveyPayload = std::array<std::uint8_t, kSurveyMaxBytes>;
inline constexpr std::uint8_t kSurveyDigestKind = 0x81;
inline constexpr int kSurveyMaxPlayers = 7;

/// One colour band as the survey sends it: bearings relative to the view's heading (deg, CCW
/// positive, so left >= right), the mean colour, and whether a side is the image border or
/// invalid data rather than an edge.
struct SurveyBand {
  float left_deg = 0.0f, right_deg = 0.0f;
  std::uint8_t y = 0, u = 0, v = 0;
  bool open_left = false, open_right = false;
};

struct SurveyChunk {
  std::uint8_t team = 0, player = 0;
  std::uint16_t sequence = 0;          ///< per sender, counts every chunk it sent
  std::uint8_t view = 0, views = 1;    ///< this view, of how many the sender surveys
  std::uint8_t chunk = 0, chunks = 1;  ///< this chunk, of how many the view needs
  float x_m = 0.0f, y_m = 0.0f;        ///< the pose the view was taken from (field frame), metres
  float heading_deg = 0.0f;            ///< direction of the optical axis, degrees [0, 360)
  int n = 0;                           ///< bands used, 0..kSurveyBandsPerChunk
  std::array<SurveyBand, kSurveyBandsPerChunk> bands{};
};

/// Bytes of a chunk of `n` bands on the wire.
constexpr std::size_t surveyChunkBytes(int n) {
  return kSurveyHeaderBytes + kSurveyBandBytes * static_cast<std::size_t>(n) + 2;
}

/// Quantises and packs `c` into `out`; returns the bytes used (surveyChunkBytes(n)), or 0 when
/// `c` cannot be sent as it is (band count, view or chunk numbers out of range). Values are
/// clamped to the wire's range. Never allocates.
std::size_t encodeSurveyChunk(const SurveyChunk& c, std::span<std::uint8_t, kSurveyMaxBytes> out);

/// Unpacks `in`. Returns nullptr on success, else the reason (size, checksum, version, a count or
/// field outside its range, bands out of order, reserved bits set). `out` is unspecified after a
/// failure. Any byte string is safe to pass (tests/demo fuzzes it).
const char* decodeSurveyChunk(std::span<const std::uint8_t> in, SurveyChunk& out);

/// Which views of which players a robot holds complete.
struct SurveyDigest {
  std::uint8_t team = 0, player = 0;
  bool settled = false;  ///< the sender holds everything and knows every teammate does (it may stop)
  int n = 0;             ///< entries used, 0..kSurveyMaxPlayers
  std::array<std::uint8_t, kSurveyMaxPlayers> players{};  ///< increasing
  std::array<std::uint64_t, kSurveyMaxPlayers> views{};   ///< bit v: view v complete
};

/// Packs `d` (6 + 9 n bytes); 0 when n or the players are out of range or not increasing.
std::size_t encodeSurveyDigest(const SurveyDigest& d, std::span<std::uint8_t, kSurveyMaxBytes> out);
/// nullptr on success, else the reason (size, checksum, kind, entries, player order).
const char* decodeSurveyDigest(std::span<const std::uint8_t> in, SurveyDigest& out);
/// True when `in` claims to be a digest (its first byte), so a receiver knows which decoder to ask.
inline bool isSurveyDigest(std::span<const std::uint8_t> in) {
  return !in.empty() && in[0] == kSurveyDigestKind;
}

}  // namespace natlm::team
