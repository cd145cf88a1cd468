#pragma once
// Recorder: samples from any thread into an MCAP file (McapWriter) through a bounded queue drained
// by a writer thread of its own, so that whoever hands a sample over never waits for the disk: a
// full queue drops the sample and counts it. One MCAP channel per topic, domain and sender (the
// samples' team and player keys, the first two bytes after the CDR encapsulation header of every
// natlm type), with the type's IDL as its schema (encoding omgidl) and the bytes as they travelled
// (message encoding cdr). Channel metadata: domain, team, player.
//
// Two queues of preallocated slots: `queue_capacity` slots of kRecordSampleMaxBytes for natlm's
// small samples, and `large_capacity` slots of kRecordLargeMaxBytes for camera frames (allocated at
// construction: 2.4 MB each). A sample goes to the smallest slot it fits.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "natlm/record/mcap_writer.hpp"
#include "natlm/record/topic_catalog.hpp"

namespace natlm::record {

/// A small slot's bytes (natlm's largest sample but frames, HeadingLikelihood, is 1520 bytes).
inline constexpr std::size_t kRecordSampleMaxBytes = 2048;
/// A large slot's bytes: the bound of a CameraFrame sample (1280 x 960 YUYV) with its header fields.
inline constexpr std::size_t kRecordLargeMaxBytes = 2457600 + 512;

struct RecorderStats {
  std::uint64_t received = 0;            ///< samples handed to push()
  std::uint64_t written = 0;             ///< Message records written
  std::uint64_t dropped_queue_full = 0;  ///< push() found the sample's queue full
  std::uint64_t dropped_malformed = 0;   ///< too large for a slot or too short to hold the keys
  std::uint64_t bytes = 0;               ///< file size so far
  std::size_t channels = 0;
};

class Recorder {
 public:
  /// Opens `path`.part (McapWriter) and starts the writer thread. `queue_capacity`: small samples,
  /// >= 1; `large_capacity`: camera frames, 0 (none kept) .. 256.
  Recorder(const std::string& path, std::size_t queue_capacity = 4096, std::size_t large_capacity = 0);
  /// Stops the writer thread; without finish() the .part file stays, readable.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Registers a topic before samples of it are pushed; returns its index for push().
  int addTopic(const TopicType& topic);
  /// From any thread: copies the sample into a free slot, or counts a drop. Never blocks on I/O (a
  /// short mutex guards the slot indices). Times: nanoseconds since the epoch.
  bool push(int topic, int domain, const std::uint8_t* data, std::size_t size, std::int64_t publish_time_ns,
            std::int64_t receive_time_ns);
  [[nodiscard]] RecorderStats stats() const;
  /// Writes what is queued, then the summary and footer, and renames the file into place.
  void finish();
  [[nodiscard]] const std::string& path() const { return writer_.path(); }

 private:
  struct Slot {
    int topic = 0;
    int domain = 0;
    std::uint32_t size = 0;
    std::int64_t publish_ns = 0, receive_ns = 0;
    std::vector<std::uint8_t> bytes;  // preallocated: the queue's slot size
  };
  /// A ring of slots: [head, head + count) hold samples, the writer thread's until it gives them back.
  struct Queue {
    Queue(std::size_t slots, std::size_t bytes);
    std::vector<Slot> slots;
    std::size_t head = 0, count = 0, taken = 0;
  };
  struct ChannelState {
    std::uint16_t id = 0;
    std::uint32_t sequence = 0;
  };
  void run();
  void writeSlot(const Slot& s);
  void writeTaken(Queue& q);

  McapWriter writer_;
  std::vector<TopicType> topics_;
  std::map<std::string, std::uint16_t> schema_ids_;
  std::map<std::tuple<int, int, int, int>, ChannelState> channels_;  // (topic, domain, team, player)
  Queue small_, large_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::string error_;  // the writer thread's failure, reported by finish()
  std::atomic<std::uint64_t> received_{0}, written_{0}, dropped_full_{0}, dropped_malformed_{0}, bytes_{0};
  std::atomic<std::size_t> channel_count_{0};
  std::thread thread_;
};

}  // namespace natlm::record
