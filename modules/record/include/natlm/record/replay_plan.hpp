#pragma once
// What natlm replay publishes: the messages of an MCAP log (mcap_reader.hpp) that it can put back
// on DDS, each with its domain, topic and IDL type, in log time order; and when, at the recorded
// timing scaled by a speed factor.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "natlm/record/mcap_reader.hpp"

namespace natlm::record {

struct ReplayItem {
  std::size_t message = 0;  ///< index into McapLog::messages
  int domain = 0;
  std::string topic;
  std::string idl_type;
  std::uint64_t offset_ns = 0;  ///< log time since the first replayed message
};

struct ReplayOptions {
  std::vector<std::string> topics;  ///< only these (empty: every channel)
  std::map<int, int> domain_map;    ///< recorded domain -> domain to publish on
  int domain_override = -1;         ///< >= 0: every channel onto this domain
};

/// The messages to replay, sorted by log time (stable). Throws std::invalid_argument naming the
/// channel when a chosen channel has no domain (and no override) or a schema that is not a natlm IDL
/// type with the omgidl encoding and cdr messages.
std::vector<ReplayItem> planReplay(const McapLog& log, const ReplayOptions& options);

}  // namespace natlm::record
