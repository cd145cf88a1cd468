#pragma once
// DdsBus: the Bus (interfaces/bus.hpp) over Fast DDS. One DomainParticipant, one Topic, DataWriter
// and DataReader per natlm topic, created on first use with QoS from named XML profiles
// (config/dds/local.xml, config/dds/team.xml), loaded by explicit path. Fast DDS headers stay in
// the .cpp (compile time; architecture.md, "Layers", 3).
//
// Receiving: a reader's listener only flags that data arrived; poll() (or waitForData() then
// poll()) takes the samples on the caller's thread, converts them into preallocated C++ values,
// verifies them and calls the subscribers. A sample that cannot be converted or fails verify() is
// dropped and counted (TopicStats::dropped_invalid); it never reaches a callback. Samples this
// participant wrote itself are skipped (the host delivers those in-process).
//
// Network rule: construction fails if the participant would use Fast DDS's builtin transports
// (multicast on every interface, the fallback of a missing or misspelled profile) unless the
// options explicitly allow it, and if any of its transports could reach another host (a UDP or TCP
// transport without an interface allowlist, or with a non-loopback address in it) unless the
// options name its profile in allow_network_profile. Both are checked on the profile before the
// participant exists and on the participant's own QoS after.
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "natlm/interfaces/bus.hpp"

namespace natlm {
class Config;
}
namespace natlm::idl {
class HeadingLikelihood;
class PoseHypotheses;
class TeamSummary;
class ColourBands;
}  // namespace natlm::idl

namespace natlm::dds {

/// Data writer / reader profile names of one topic (XML profile_name attributes), and how stale the
/// topic may get. Readers ask for no deadline (a writer that offers none still matches): staleness is
/// the receiver's measure, TopicStats::deadline_missed counting each `stale_after_ms` without a new
/// sample once one arrived (0: not counted).
struct TopicQos {
  std::string writer_profile;
  std::string reader_profile;
  double stale_after_ms = 0.0;
};

struct DdsBusOptions {
  std::vector<std::string> profile_files;  ///< XML profile files, loaded in order
  std::string participant_profile = "natlm_local";
  int domain_id = 0;      ///< 0..232
  std::uint8_t team = 0;  ///< team key written into samples that lack one
  TopicQos default_qos{"natlm_sensor_writer", "natlm_sensor_reader", 66.0};  ///< two frames at 30 Hz
  std::map<std::string, TopicQos, std::less<>> topic_qos;                    ///< per-topic overrides
  VerifyContext verify;                   ///< receivers' checks (known senders, bins, ...)
  bool check_stamp_age = false;           ///< also reject stale / future stamps (system clock)
  bool allow_builtin_transports = false;  ///< leave loopback only if a user's config says so
  /// The participant profile allowed to leave this host (a real team's robots); empty: none.
  std::string allow_network_profile;
  /// Simulated loss: the share of published samples this bus drops instead of writing, in a seeded,
  /// reproducible pattern (DropBus::nextDrop), counted as dropped_injected. 0: none (config drop_rate).
  double drop_rate = 0.0;
  std::uint64_t drop_seed = 1;  ///< the pattern's seed (config drop_seed)

  /// From a `dds` config section: profile_files (list, relative to `base_dir`), participant_profile,
  /// domain_id, team, writer_profile, reader_profile, optional stale_after_ms (default 0), known_players
  /// (list), check_stamp_age, allow_builtin_transports, optional allow_network_profile, optional
  /// drop_rate (0..1, default 0) and drop_seed, optional `topics` list of {name, writer_profile,
  /// reader_profile, optional stale_after_ms}. Any other key is refused.
  static DdsBusOptions fromConfig(const Config& section, const std::string& base_dir);
  /// One profile file, a participant profile from it, a domain and the default topic QoS.
  static DdsBusOptions forProfile(const std::string& profile_file, const std::string& participant, int domain,
                                  const TopicQos& qos) {
    DdsBusOptions o;
    o.profile_files = {profile_file};
    o.participant_profile = participant;
    o.domain_id = domain;
    o.default_qos = qos;
    return o;
  }
};

class DdsBus final : public Bus {
 public:
  /// Throws std::runtime_error naming what failed: a profile file, the participant profile, a type.
  explicit DdsBus(const DdsBusOptions& options);
  ~DdsBus() override;
  DdsBus(const DdsBus&) = delete;
  DdsBus& operator=(const DdsBus&) = delete;

  void publishErased(std::string_view topic, std::string_view type, const void* sample) override;
  void subscribeErased(std::string_view topic, std::string_view type, ErasedCallback callback,
                       ErasedVerify verify) override;
  int poll() override;
  [[nodiscard]] TopicStats stats(std::string_view topic) const override;
  [[nodiscard]] std::vector<std::string> topics() const override;

  /// Blocks until some reader has data or `timeout` passed; true if data is waiting.
  bool waitForData(std::chrono::microseconds timeout);
  /// Blocks until `topic`'s writer (or, if it has none, its reader) has matched `count` remote
  /// endpoints or `timeout` passed. The topic's writer/reader must exist already.
  bool waitForMatch(std::string_view topic, int count, std::chrono::milliseconds timeout);
  /// Waits until every sample written on `topic` is acknowledged (reliable writers).
  bool waitForAcknowledgments(std::string_view topic, std::chrono::milliseconds timeout);
  /// Creates the writer of `topic` now (it is otherwise created by the first publish()).
  void advertise(std::string_view topic, std::string_view type);
  void resetLatency();

  // Hostile-input testing: publish an IDL value as it is, without the C++ conversion.
  void publishIdl(std::string_view topic, const idl::HeadingLikelihood& sample);
  void publishIdl(std::string_view topic, const idl::PoseHypotheses& sample);
  void publishIdl(std::string_view topic, const idl::TeamSummary& sample);
  void publishIdl(std::string_view topic, const idl::ColourBands& sample);

  /// Whether the options name `topic` in their per-topic list (DdsBusOptions::topic_qos).
  [[nodiscard]] bool lists(std::string_view topic) const;
  /// Whether a host sends and receives `topic` of `type` over this bus: every type DDS carries,
  /// those of ddsOnListedTopicsOnly only where lists(topic).
  [[nodiscard]] bool carries(std::string_view topic, std::string_view type) const;

  [[nodiscard]] bool usesBuiltinTransports() const;
  [[nodiscard]] int domainId() const;
  /// Incompatible QoS reported by Fast DDS so far (a remote endpoint on one of this bus's topics that
  /// cannot match): each (topic, side, policy) once, as printed to stderr when it happened.
  [[nodiscard]] std::vector<std::string> qosMismatches() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// The C++ representation names DdsBus can carry ("HeadingLikelihood", ...).
std::vector<std::string> ddsTypeNames();
bool ddsSupports(std::string_view type);
/// Types a host sends and receives over DDS only on the topics its `dds.topics` config lists
/// (DdsBus::lists): camera frames, too large to copy onto the bus unasked, and the firmware's other
/// inputs (odometry, field features, game events), which a robot's own modules take in-process.
bool ddsOnListedTopicsOnly(std::string_view type);

}  // namespace natlm::dds
