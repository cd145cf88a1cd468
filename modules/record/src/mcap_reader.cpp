// natlm's MCAP reader (mcap_reader.hpp): record by record, every length checked against what is left.
#include "natlm/record/mcap_reader.hpp"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace natlm::record {
namespace {

constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

/// Bounds-checked little-endian fields of one record's content.
class Fields {
 public:
  Fields(const std::string& bytes, std::uint64_t begin, std::uint64_t end)
      : b_(bytes), pos_(begin), end_(end) {}
  bool u8(std::uint8_t& v) { return raw(&v, 1); }
  bool u16(std::uint16_t& v) { return raw(&v, 2); }
  bool u32(std::uint32_t& v) { return raw(&v, 4); }
  bool u64(std::uint64_t& v) { return raw(&v, 8); }
  bool string(std::string& s) {
    std::uint32_t n = 0;
    if (!u32(n) || n > end_ - pos_) return false;
    s.assign(b_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  bool map(McapMetadata& m) {
    std::uint32_t n = 0;
    if (!u32(n) || n > end_ - pos_) return false;
    const std::uint64_t stop = pos_ + n;
    Fields inner(b_, pos_, stop);
    while (inner.pos_ < stop) {
      std::string k, v;
      if (!inner.string(k) || !inner.string(v)) return false;
      m.emplace_back(std::move(k), std::move(v));
    }
    pos_ = stop;
    return true;
  }
  [[nodiscard]] std::uint64_t pos() const { return pos_; }
  [[nodiscard]] std::uint64_t left() const { return end_ - pos_; }

 private:
  bool raw(void* v, std::size_t n) {
    if (end_ - pos_ < n) return false;
    std::memcpy(v, b_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  const std::string& b_;
  std::uint64_t pos_, end_;
};

}  // namespace

std::string McapChannelRecord::meta(const std::string& key, const std::string& fallback) const {
  for (const auto& [k, v] : metadata)
    if (k == key) return v;
  return fallback;
}

const McapChannelRecord* McapLog::channel(std::uint16_t id) const {
  for (const auto& c : channels)
    if (c.id == id) return &c;
  return nullptr;
}

const McapSchemaRecord* McapLog::schema(std::uint16_t id) const {
  for (const auto& s : schemas)
    if (s.id == id) return &s;
  return nullptr;
}

McapLog parseMcap(std::string bytes, const std::string& name) {
  McapLog log;
  log.name = name;
  log.bytes = std::move(bytes);
  const std::string& b = log.bytes;
  const auto fail = [&](std::uint64_t offset, const std::string& why) {
    log.error = name + ": offset " + std::to_string(offset) + ": " + why;
    log.error_offset = offset;
    return log;
  };
  if (b.size() < 8 || std::memcmp(b.data(), kMagic, 8) != 0) return fail(0, "not an MCAP file (no magic)");
  std::uint64_t pos = 8;
  bool header = false, data_end = false;
  while (pos < b.size()) {
    const std::uint64_t record = pos;
    if (b.size() - pos < 9)
      return fail(record, "truncated record (" + std::to_string(b.size() - pos) + " bytes left)");
    const auto op = static_cast<std::uint8_t>(b[pos]);
    std::uint64_t length = 0;
    std::memcpy(&length, b.data() + pos + 1, 8);
    const std::uint64_t begin = pos + 9;
    if (length > b.size() - begin)
      return fail(record, "truncated record (opcode " + std::to_string(op) + ", length " +
                              std::to_string(length) + ", " + std::to_string(b.size() - begin) +
                              " bytes left)");
    const std::uint64_t end = begin + length;
    Fields f(b, begin, end);
    if (!header && op != 0x01)
      return fail(record, "the first record is not a Header (opcode " + std::to_string(op) + ")");
    switch (op) {
      case 0x01: {  // Header
        std::string profile, library;
        if (header) return fail(record, "a second Header");
        if (!f.string(profile) || !f.string(library)) return fail(record, "malformed Header");
        header = true;
        break;
      }
      case 0x02: {  // Footer, then the closing magic
        std::uint64_t a = 0, c = 0;
        std::uint32_t crc = 0;
        if (!f.u64(a) || !f.u64(c) || !f.u32(crc)) return fail(record, "malformed Footer");
        if (b.size() - end != 8 || std::memcmp(b.data() + end, kMagic, 8) != 0)
          return fail(end, "no closing magic after the Footer");
        log.complete = true;
        return log;
      }
      case 0x03: {  // Schema
        McapSchemaRecord s;
        if (!f.u16(s.id) || !f.string(s.name) || !f.string(s.encoding) || !f.string(s.data))
          return fail(record, "malformed Schema");
        if (s.id == 0) return fail(record, "Schema with id 0");
        if (const auto* known = log.schema(s.id)) {
          if (known->name != s.name || known->data != s.data)
            return fail(record, "Schema " + std::to_string(s.id) + " redefined differently");
        } else {
          log.schemas.push_back(std::move(s));
        }
        break;
      }
      case 0x04: {  // Channel
        McapChannelRecord c;
        if (!f.u16(c.id) || !f.u16(c.schema_id) || !f.string(c.topic) || !f.string(c.message_encoding) ||
            !f.map(c.metadata))
          return fail(record, "malformed Channel");
        if (c.schema_id != 0 && log.schema(c.schema_id) == nullptr)
          return fail(record, "Channel " + std::to_string(c.id) + " names unknown schema " +
                                  std::to_string(c.schema_id));
        if (const auto* known = log.channel(c.id)) {
          if (known->topic != c.topic || known->schema_id != c.schema_id)
            return fail(record, "Channel " + std::to_string(c.id) + " redefined differently");
        } else {
          log.channels.push_back(std::move(c));
        }
        break;
      }
      case 0x05: {  // Message
        McapMessageRecord m;
        if (data_end) return fail(record, "Message after DataEnd");
        if (!f.u16(m.channel_id) || !f.u32(m.sequence) || !f.u64(m.log_time_ns) || !f.u64(m.publish_time_ns))
          return fail(record, "malformed Message");
        if (log.channel(m.channel_id) == nullptr)
          return fail(record, "Message on unknown channel " + std::to_string(m.channel_id));
        if (f.left() > 0xFFFFFFFFu) return fail(record, "Message larger than 4 GiB");
        m.data_offset = f.pos();
        m.size = static_cast<std::uint32_t>(f.left());
        log.messages.push_back(m);
        break;
      }
      case 0x06:
        return fail(record, "Chunk records are not read by natlm (write the file without chunks)");
      case 0x0F:
        data_end = true;
        break;
      default:  // other records (indexes, statistics, attachments, metadata): skipped, as the spec allows
        break;
    }
    pos = end;
  }
  return fail(pos, "ends without Footer (cut off)");
}

McapLog loadMcap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("natlm: cannot open " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw std::runtime_error("natlm: cannot read " + path);
  return parseMcap(std::move(ss).str(), path);
}

}  // namespace natlm::record
