#pragma once
// TeamPayloadLink: one team topic of raw byte payloads (interfaces' representations do not have
// them: the codec is the contract, e.g. survey_codec.hpp) over its own Fast DDS participant.
// Profiles are loaded by explicit path and chosen by name, as DdsBus does; construction fails if
// the participant would use Fast DDS's builtin (multicast, every interface) transports or a transport
// that could reach another host (participant_guard.hpp, as DdsBus).
// Fast DDS headers stay in the .cpp (fastdds-notes.md: compile time).
//
// Receiving: poll() takes every waiting sample on the caller's thread and hands its bytes to the
// callback; samples this participant wrote are skipped, samples whose length field exceeds the
// payload are dropped and counted (the callback never sees them).
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "natlm/team/team_auth.hpp"

namespace natlm::dds {

inline constexpr std::size_t kTeamPayloadMaxBytes = 128;  ///< league limit on one team message

struct TeamPayloadLinkOptions {
  std::vector<std::string> profile_files;  ///< XML profile files, loaded in order
  std::string participant_profile = "natlm_team";
  int domain_id = 0;  ///< 0..232
  std::string topic = "natlm/team/survey";
  std::string writer_profile = "natlm_team_writer", reader_profile = "natlm_team_reader";
  bool allow_builtin_transports = false;
  /// Authenticate the payloads (team/team_auth.hpp): send() seals each (so a payload holds at most
  /// kTeamPayloadMaxBytes - kTeamAuthBytes = 104 bytes: a survey chunk of up to
  /// team::kSurveyAuthBandsPerChunk bands), poll() opens each and drops, counting, another team's
  /// (not `team`), a forged and a replayed one. Kinds: a survey digest (its first byte) or chunk.
  bool authenticate = false;
  team::TeamKey key = team::demoTeamKey();  ///< config/dds/team_auth.yml (team::loadTeamKey)
  std::uint8_t team = 0;                    ///< this robot's team: the only one accepted
  std::string allow_network_profile;        ///< the participant profile allowed off loopback; empty: none
  /// Simulated loss: the share of sent payloads dropped instead of written (send() still returns
  /// true, as on a lossy link), seeded and reproducible (DropBus::nextDrop); counted in dropped_injected.
  double drop_rate = 0.0;
  std::uint64_t drop_seed = 1;
};

struct TeamPayloadStats {
  std::uint64_t sent = 0, send_failed = 0, received = 0, dropped_length = 0;
  std::uint64_t dropped_injected = 0;  ///< sent payloads dropped by the simulated loss (drop_rate)
  std::uint64_t dropped_foreign_team = 0, dropped_forged = 0, dropped_replayed = 0;  ///< authenticate only
};

class TeamPayloadLink {
 public:
  /// Throws std::runtime_error naming what failed (profile file, participant profile, QoS profile).
  explicit TeamPayloadLink(const TeamPayloadLinkOptions& options);
  ~TeamPayloadLink();
  TeamPayloadLink(const TeamPayloadLink&) = delete;
  TeamPayloadLink& operator=(const TeamPayloadLink&) = delete;

  /// Writes `bytes` (at most kTeamPayloadMaxBytes) keyed by team and player; false if too long
  /// or the writer refused it (counted in stats().send_failed).
  bool send(std::uint8_t team, std::uint8_t player, std::span<const std::uint8_t> bytes);
  /// Delivers every waiting sample (player, bytes); the span is valid during the call. Returns
  /// the samples delivered.
  int poll(const std::function<void(std::uint8_t player, std::span<const std::uint8_t> bytes)>& on_payload);
  /// Blocks until data waits or `timeout` passed.
  bool waitForData(std::chrono::milliseconds timeout);
  /// Blocks until the writer matched `count` readers and the reader `count` writers (this link's
  /// own count too), or `timeout` passed. Both directions: a best-effort sample sent before the
  /// receiving reader knows the writer is lost.
  bool waitForMatch(int count, std::chrono::milliseconds timeout);
  [[nodiscard]] int matchedReaders() const;
  [[nodiscard]] int matchedWriters() const;
  [[nodiscard]] const TeamPayloadStats& stats() const;
  [[nodiscard]] bool usesBuiltinTransports() const;
  /// Incompatible QoS reported so far (DdsBus::qosMismatches).
  [[nodiscard]] std::vector<std::string> qosMismatches() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace natlm::dds
