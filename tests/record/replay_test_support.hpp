#pragma once
// For the replay tests: the messages of a log by their samples' stamps, and natlm record's
// arguments for one domain over the project's profiles.
#include <cstdint>
#include <cstring>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "natlm/record/mcap_reader.hpp"

namespace natlm::record::test {

/// A sample's stamp from its CDR bytes: the 4-byte header, the team and player keys, then the
/// stamp aligned to 8 (every natlm type).
inline std::int64_t stampOf(std::span<const std::uint8_t> b) {
  std::int64_t v = 0;
  if (b.size() >= 20) std::memcpy(&v, b.data() + 12, 8);
  return v;
}

/// stamp -> bytes of every message on `topic`.
inline std::map<std::int64_t, std::string> byStamp(const McapLog& log, const std::string& topic) {
  std::map<std::int64_t, std::string> out;
  for (const auto& m : log.messages)
    if (log.channel(m.channel_id)->topic == topic) {
      const auto d = log.data(m);
      out[stampOf(d)] = std::string(reinterpret_cast<const char*>(d.data()), d.size());
    }
  return out;
}

/// `natlm record` of `topics` on `domain` into `out`, quiet, over config/dds/local.xml.
inline std::vector<std::string> recordArgs(const std::string& out, int domain,
                                           const std::vector<std::string>& topics) {
  std::vector<std::string> a = {"record",
                                "--out",
                                out,
                                "--domain",
                                std::to_string(domain),
                                "--profile-file",
                                std::string(NATLM_SOURCE_DIR) + "/config/dds/local.xml",
                                "--quiet"};
  for (const auto& t : topics) a.insert(a.end(), {"--topic", t});
  return a;
}

}  // namespace natlm::record::test
