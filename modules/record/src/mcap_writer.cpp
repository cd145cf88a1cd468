// McapWriter (mcap_writer.hpp): records as the MCAP specification lays them out, little-endian.
#include "natlm/record/mcap_writer.hpp"

#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace natlm::record {
namespace {

static_assert(std::endian::native == std::endian::little,
              "MCAP is little-endian; this writer copies integers as they are");

constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr std::size_t kPendingFlushBytes = 64 * 1024;

enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kStatistics = 0x0B,
  kDataEnd = 0x0F,
};

std::runtime_error ioError(const std::string& path, const char* what) {
  return std::runtime_error("natlm record: " + path + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

McapWriter::McapWriter(std::string path, std::string library) : path_(std::move(path)) {
  file_ = std::fopen(partPath().c_str(), "wb");
  if (file_ == nullptr) throw ioError(partPath(), "cannot create");
  pending_.reserve(kPendingFlushBytes * 2);
  record_.reserve(4096);
  pending_.append(kMagic, sizeof kMagic);
  offset_ = sizeof kMagic;
  beginRecord(kHeader);
  putString("");  // profile: none of the well-known ones
  putString(library);
  endRecord();
  flush();
}

McapWriter::~McapWriter() {
  if (file_ == nullptr) return;
  try {
    if (!finished_) flush();
  } catch (...) {
    // A destructor does not report: the .part file keeps what reached it.
  }
  std::fclose(file_);
}

void McapWriter::putU16(std::uint16_t v) { put(&v, 2); }
void McapWriter::putU32(std::uint32_t v) { put(&v, 4); }
void McapWriter::putU64(std::uint64_t v) { put(&v, 8); }
void McapWriter::put(const void* data, std::size_t size) {
  record_.append(static_cast<const char*>(data), size);
}
void McapWriter::putString(std::string_view s) {
  putU32(static_cast<std::uint32_t>(s.size()));
  put(s.data(), s.size());
}

void McapWriter::beginRecord(std::uint8_t opcode) {
  record_.clear();
  putU8(opcode);
  putU64(0);  // content length, set by endRecord()
}

void McapWriter::endRecord() {
  const std::uint64_t length = record_.size() - 9;
  std::memcpy(record_.data() + 1, &length, 8);
  pending_ += record_;
  offset_ += record_.size();
  if (pending_.size() >= kPendingFlushBytes) writeOut(pending_), pending_.clear();
}

void McapWriter::writeOut(const std::string& bytes) {
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    throw ioError(partPath(), "write failed");
}

void McapWriter::flush() {
  writeOut(pending_);
  pending_.clear();
  if (std::fflush(file_) != 0) throw ioError(partPath(), "write failed");
}

void McapWriter::schemaRecord(std::uint16_t id, const std::string& name, const std::string& encoding,
                              std::string_view data) {
  beginRecord(kSchema);
  putU16(id);
  putString(name);
  putString(encoding);
  putString(data);  // bytes: uint32 length, then the bytes
  endRecord();
}

void McapWriter::channelRecord(std::uint16_t id, std::uint16_t schema_id, const std::string& topic,
                               const std::string& message_encoding, const McapMetadata& metadata) {
  beginRecord(kChannel);
  putU16(id);
  putU16(schema_id);
  putString(topic);
  putString(message_encoding);
  std::uint32_t map_bytes = 0;
  for (const auto& [k, v] : metadata) map_bytes += static_cast<std::uint32_t>(8 + k.size() + v.size());
  putU32(map_bytes);
  for (const auto& [k, v] : metadata) putString(k), putString(v);
  endRecord();
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding,
                                    std::string_view data) {
  if (schemas_.size() >= 65535)
    throw std::length_error("natlm record: " + path_ + ": more than 65535 schemas");
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  schemas_.push_back({name, encoding, std::string(data)});
  schemaRecord(id, name, encoding, data);
  return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding, const McapMetadata& metadata) {
  if (channels_.size() >= 65535)
    throw std::length_error("natlm record: " + path_ + ": more than 65535 channels");
  if (schema_id > schemas_.size()) throw std::logic_error("McapWriter::addChannel: unknown schema id");
  const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
  channels_.push_back({schema_id, topic, message_encoding, metadata});
  channelRecord(id, schema_id, topic, message_encoding, metadata);
  return id;
}

void McapWriter::addMessage(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                            std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size) {
  if (channel_id == 0 || channel_id > channels_.size())
    throw std::logic_error("McapWriter::addMessage: unknown channel id");
  beginRecord(kMessage);
  putU16(channel_id);
  putU32(sequence);
  putU64(log_time_ns);
  putU64(publish_time_ns);
  put(data, size);
  endRecord();
  ++channel_counts_[channel_id];
  if (messages_ == 0 || log_time_ns < first_time_) first_time_ = log_time_ns;
  if (log_time_ns > last_time_) last_time_ = log_time_ns;
  ++messages_;
}

void McapWriter::finish() {
  if (finished_) return;
  beginRecord(kDataEnd);
  putU32(0);  // data section CRC: not computed
  endRecord();
  const std::uint64_t summary_start = offset_;
  for (std::size_t i = 0; i < schemas_.size(); ++i)
    schemaRecord(static_cast<std::uint16_t>(i + 1), schemas_[i].name, schemas_[i].encoding, schemas_[i].data);
  for (std::size_t i = 0; i < channels_.size(); ++i)
    channelRecord(static_cast<std::uint16_t>(i + 1), channels_[i].schema_id, channels_[i].topic,
                  channels_[i].encoding, channels_[i].metadata);
  beginRecord(kStatistics);
  putU64(messages_);
  putU16(static_cast<std::uint16_t>(schemas_.size()));
  putU32(static_cast<std::uint32_t>(channels_.size()));
  putU32(0);  // attachments
  putU32(0);  // metadata
  putU32(0);  // chunks
  putU64(first_time_);
  putU64(last_time_);
  putU32(static_cast<std::uint32_t>(channel_counts_.size() * 10));
  for (const auto& [id, n] : channel_counts_) putU16(id), putU64(n);
  endRecord();
  beginRecord(kFooter);
  putU64(summary_start);
  putU64(0);  // no summary offset section
  putU32(0);  // summary CRC: not computed
  endRecord();
  pending_.append(kMagic, sizeof kMagic);
  offset_ += sizeof kMagic;
  flush();
  if (::fsync(::fileno(file_)) != 0) throw ioError(partPath(), "fsync failed");
  if (std::fclose(file_) != 0) {
    file_ = nullptr;
    throw ioError(partPath(), "close failed");
  }
  file_ = nullptr;
  std::error_code ec;
  std::filesystem::rename(partPath(), path_, ec);
  if (ec)
    throw std::runtime_error("natlm record: renaming " + partPath() + " to " + path_ + ": " + ec.message());
  finished_ = true;
}

}  // namespace natlm::record
