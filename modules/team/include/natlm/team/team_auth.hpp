#pragma once
// Team messages authenticated: every team payload (a team summary, a survey chunk or digest) goes
// out with a counter and a message authentication code under the team's key, and a receiver drops
// (and counts) what is not for it:
//   - another team's message (the team byte, byte 1 of every team codec's payload),
//   - a forged or altered one (the tag does not verify under the key),
//   - a replayed one (its counter is not above the last accepted from that player for that kind).
//
// Sealed message: payload || counter uint64 LE || tag (16 bytes): 24 bytes more than the codec's
// payload (a team summary 48 -> 72 bytes, a survey chunk at most 98 -> 122: within the league's 128).
// tag = BLAKE2b-128 keyed with the 32-byte team key (libsodium's crypto_generichash) over
//   kind || payload || counter
// so that a message of one kind cannot pass as another. The counter a sender writes is the wall
// clock in microseconds (made strictly increasing), so a sender that restarts goes on above what
// its receivers accepted before.
//
// The key comes from config (config/dds/team_auth.yml, loadTeamKey): 64 hex digits, a team's own
// secret, or "demo", the published demo/test key (every natlm install has it: it keeps out other
// teams' messages by team and garbage by tag, not an attacker).
#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <span>
#include <string>

namespace natlm {
class Config;
}

namespace natlm::team {

inline constexpr std::size_t kTeamKeyBytes = 32;
inline constexpr std::size_t kTeamTagBytes = 16;
inline constexpr std::size_t kTeamCounterBytes = 8;
inline constexpr std::size_t kTeamAuthBytes = kTeamCounterBytes + kTeamTagBytes;

/// Message kinds (the first byte under the tag): a sealed message of one kind never opens as another.
enum class TeamMessageKind : std::uint8_t { kSummary = 1, kSurveyChunk = 2, kSurveyDigest = 3 };

struct TeamKey {
  std::array<std::uint8_t, kTeamKeyBytes> bytes{};
};

/// The published demo/test key (BLAKE2b-256 of "natlm demo team key"): not a secret.
TeamKey demoTeamKey();
/// 64 hex digits, or "demo". Throws ConfigError naming `where` otherwise.
TeamKey teamKeyFromText(const std::string& text, const std::string& where);
/// The key at `key` of a config (config/dds/team_auth.yml). Throws ConfigError naming file and key.
TeamKey loadTeamKey(const Config& c);

/// What a receiver dropped and accepted (a host reads and prints these).
struct TeamAuthStats {
  std::uint64_t sealed = 0;        ///< messages this side sealed
  std::uint64_t accepted = 0;      ///< opened: right team, tag verified, counter new
  std::uint64_t foreign_team = 0;  ///< another team's message
  std::uint64_t forged = 0;        ///< tag did not verify (altered, another key, or not sealed)
  std::uint64_t replayed = 0;      ///< counter not above the last accepted of its player and kind
  std::uint64_t malformed = 0;     ///< too short to hold a team byte, a player and the trailer
  [[nodiscard]] std::uint64_t dropped() const { return foreign_team + forged + replayed + malformed; }
};

/// One side of the team channel: seals what it sends, opens what it receives. Thread-safe; never
/// allocates after construction.
class TeamAuthenticator {
 public:
  /// `team`: this robot's team, the only one whose messages it accepts.
  TeamAuthenticator(const TeamKey& key, std::uint8_t team);

  /// Appends counter and tag to the `len` payload bytes at the start of `buf`. Returns the sealed
  /// size (len + kTeamAuthBytes), or 0 when `buf` cannot hold it or the payload is shorter than 3
  /// bytes (version, team, player).
  std::size_t seal(TeamMessageKind kind, std::span<std::uint8_t> buf, std::size_t len);
  /// Checks a sealed message. nullptr and the payload's length in `payload_len` when accepted; else
  /// the reason ("foreign team", "forged", "replayed", "malformed"), counted in stats().
  const char* open(TeamMessageKind kind, std::span<const std::uint8_t> message, std::size_t& payload_len);

  [[nodiscard]] TeamAuthStats stats() const;
  [[nodiscard]] std::uint8_t team() const { return team_; }

 private:
  TeamKey key_;
  std::uint8_t team_;
  mutable std::mutex mutex_;
  std::uint64_t last_sent_ = 0;
  std::array<std::array<std::uint64_t, 256>, 4> last_accepted_{};  // [kind][player]
  TeamAuthStats stats_;
};

/// Writes the tag of kind || bytes under `key` (kTeamTagBytes). For tests and the fuzz targets.
void teamTag(const TeamKey& key, TeamMessageKind kind, std::span<const std::uint8_t> bytes,
             std::span<std::uint8_t, kTeamTagBytes> tag);

}  // namespace natlm::team
