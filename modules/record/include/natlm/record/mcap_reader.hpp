#pragma once
// natlm's MCAP reader: the files McapWriter writes (records without chunks) and any other MCAP file
// without chunks. It never throws on content: a truncated or corrupted file gives what was readable
// up to the last complete record and an error naming the file and the byte offset where reading
// stopped. Chunked files (other writers' default, often compressed) are refused with that error at
// the first Chunk record.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "natlm/record/mcap_writer.hpp"

namespace natlm::record {

struct McapSchemaRecord {
  std::uint16_t id = 0;
  std::string name, encoding, data;
};

struct McapChannelRecord {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic, message_encoding;
  McapMetadata metadata;
  /// The value of `key` in the metadata, or `fallback`.
  [[nodiscard]] std::string meta(const std::string& key, const std::string& fallback = "") const;
};

struct McapMessageRecord {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::uint64_t data_offset = 0;  ///< into McapLog::bytes
  std::uint32_t size = 0;
};

struct McapLog {
  std::string name;   ///< the file, for messages
  std::string bytes;  ///< the whole file
  std::vector<McapSchemaRecord> schemas;
  std::vector<McapChannelRecord> channels;
  std::vector<McapMessageRecord> messages;  ///< in file order
  bool complete = false;                    ///< Footer and closing magic read
  std::string error;                        ///< empty, or why reading stopped early ("<file>: offset N: ...")
  std::uint64_t error_offset = 0;

  [[nodiscard]] std::span<const std::uint8_t> data(const McapMessageRecord& m) const {
    return {reinterpret_cast<const std::uint8_t*>(bytes.data()) + m.data_offset, m.size};
  }
  [[nodiscard]] const McapChannelRecord* channel(std::uint16_t id) const;
  [[nodiscard]] const McapSchemaRecord* schema(std::uint16_t id) const;
};

/// Reads `bytes` (the file's content) named `name`. Never throws on content.
McapLog parseMcap(std::string bytes, const std::string& name);
/// Reads the file at `path`; throws std::runtime_error naming it if it cannot be read.
McapLog loadMcap(const std::string& path);

}  // namespace natlm::record
