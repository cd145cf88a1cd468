#pragma once
// RawTap: natlm's DDS topics as bytes, for recording and replaying them (modules/record). A reader
// hands over each sample's serialized form exactly as it travelled (CDR with its 4-byte
// encapsulation header), never converted or verified; a writer publishes such bytes as they are.
// Both use a type that carries the bytes but announces the IDL type's name and keys, so natlm's own
// endpoints (and any other program's) match it.
//
// The participant obeys the network rule of DdsBus (dds_bus.hpp): loopback only unless the options
// name the profile that may leave the host. Readers take the topic's reader profile with a deeper
// history (`reader_depth`), so that a burst is not collapsed to its newest sample before it is taken.
//
// Sizes: a sample may be as large as its IDL type's bound (rawMaxBytes: 1520 bytes for a heading
// likelihood, 2.4 MB for a camera frame); larger ones are dropped and counted. Topics of a type
// whose bound exceeds kRawLargeBytes (camera frames) keep their history in memory allocated as
// samples arrive and reused (Fast DDS's DYNAMIC_REUSABLE), at most `large_reader_depth` samples
// per sender, instead of the profile's preallocated pool.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace natlm::dds {

/// Types whose serialized bound exceeds this many bytes are "large" (see above).
inline constexpr std::size_t kRawLargeBytes = 65536;

struct RawTapOptions {
  std::vector<std::string> profile_files;  ///< XML profile files, loaded in order
  std::string participant_profile = "natlm_local";
  int domain_id = 0;  ///< 0..232
  std::string reader_profile = "natlm_sensor_reader";
  std::string writer_profile = "natlm_sensor_writer";
  int reader_depth = 64;       ///< history kept per instance (team, player) until taken, 1..4096
  int large_reader_depth = 4;  ///< the same for topics of a large type (camera frames), 1..64
  bool allow_builtin_transports = false;
  std::string allow_network_profile;
};

/// One received sample. `data` is valid only during the callback.
struct RawArrival {
  std::string_view topic;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::int64_t publish_time_ns = 0;  ///< the writer's source timestamp (system clock, ns since the epoch)
  std::int64_t receive_time_ns = 0;  ///< when this reader took it (system clock, ns since the epoch)
};

class RawTap {
 public:
  /// Runs on Fast DDS's receive threads (possibly two at once for different topics): keep it short.
  using Callback = std::function<void(const RawArrival&)>;

  /// Throws std::runtime_error naming the profile file, participant profile or transport that failed.
  explicit RawTap(const RawTapOptions& options);
  ~RawTap();
  RawTap(const RawTap&) = delete;
  RawTap& operator=(const RawTap&) = delete;

  /// Reads `topic` as `idl_type` (e.g. "natlm::idl::HeadingLikelihood", rawIdlTypeNames()).
  void subscribe(const std::string& topic, const std::string& idl_type, Callback callback);
  /// Creates the writer of `topic` now.
  void advertise(const std::string& topic, const std::string& idl_type);
  /// Publishes serialized bytes (encapsulation header first) on an advertised topic; false if the
  /// bytes are not a sample of its type or the writer refused them.
  bool write(std::string_view topic, const std::uint8_t* data, std::size_t size);
  /// Remote endpoints matched by `topic`'s writer (or, without one, its reader).
  [[nodiscard]] int matched(std::string_view topic) const;
  bool waitForMatch(std::string_view topic, int count, std::chrono::milliseconds timeout) const;
  /// Samples larger than their type's bound or not decodable as their type, over all topics.
  [[nodiscard]] std::uint64_t rejected() const;
  [[nodiscard]] int domainId() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// The IDL type names a RawTap carries ("natlm::idl::HeadingLikelihood", ...).
std::vector<std::string> rawIdlTypeNames();
/// The largest serialized sample of an IDL type, its encapsulation header included (0: unknown type).
std::size_t rawMaxBytes(const std::string& idl_type);

}  // namespace natlm::dds
