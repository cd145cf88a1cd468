#pragma once
// McapWriter: an MCAP file (the log format of Foxglove and ROS 2 bags; specification at
// mcap.dev/spec, major version 0) written record by record without chunks or compression:
// magic, Header, then Schema, Channel and Message records as they come, and at finish() DataEnd, a
// summary section (the schemas, channels and a Statistics record), Footer and magic.
//
// Atomic: records go to `<path>.part`; finish() flushes, syncs and renames it to `path`. Until then
// (a crash, a full disk) the .part file holds whole records up to the last flush, and natlm's
// reader (mcap_reader.hpp) reads it up to its last complete record. Not thread-safe: one writer
// thread (Recorder, recorder.hpp) owns it.
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace natlm::record {

using McapMetadata = std::vector<std::pair<std::string, std::string>>;

class McapWriter {
 public:
  /// Creates `path`.part (replacing one left there) and writes magic and Header (profile "",
  /// library `library`). Throws std::runtime_error naming the file if it cannot be written.
  explicit McapWriter(std::string path, std::string library = "natlm");
  /// Without finish(): the .part file is closed and left as it is.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// A Schema record; returns its id (1, 2, ...).
  std::uint16_t addSchema(const std::string& name, const std::string& encoding, std::string_view data);
  /// A Channel record over `schema_id` (0: none); returns its id (1, 2, ...).
  std::uint16_t addChannel(std::uint16_t schema_id, const std::string& topic,
                           const std::string& message_encoding, const McapMetadata& metadata);
  /// A Message record: times in nanoseconds (log: when recorded, publish: the writer's stamp).
  void addMessage(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                  std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size);
  /// Hands what is buffered to the operating system (whole records only: a record is buffered
  /// before it is written).
  void flush();
  /// DataEnd, summary, Footer, magic; fsync; rename to the final path. Throws on a write error.
  void finish();

  [[nodiscard]] std::uint64_t bytesWritten() const { return offset_; }
  [[nodiscard]] std::uint64_t messageCount() const { return messages_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string partPath() const { return path_ + ".part"; }

 private:
  void beginRecord(std::uint8_t opcode);
  void endRecord();
  void put(const void* data, std::size_t size);
  void putU8(std::uint8_t v) { put(&v, 1); }
  void putU16(std::uint16_t v);
  void putU32(std::uint32_t v);
  void putU64(std::uint64_t v);
  void putString(std::string_view s);
  void writeOut(const std::string& bytes);
  void schemaRecord(std::uint16_t id, const std::string& name, const std::string& encoding,
                    std::string_view data);
  void channelRecord(std::uint16_t id, std::uint16_t schema_id, const std::string& topic,
                     const std::string& message_encoding, const McapMetadata& metadata);

  struct SchemaInfo {
    std::string name, encoding, data;
  };
  struct ChannelInfo {
    std::uint16_t schema_id;
    std::string topic, encoding;
    McapMetadata metadata;
  };

  std::string path_;
  std::FILE* file_ = nullptr;
  std::string record_;   // the record being built (opcode, length, content)
  std::string pending_;  // whole records not yet written to the file
  std::uint64_t offset_ = 0;
  bool finished_ = false;
  std::vector<SchemaInfo> schemas_;
  std::vector<ChannelInfo> channels_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t messages_ = 0;
  std::uint64_t first_time_ = 0, last_time_ = 0;
};

}  // namespace natlm::record
