// planReplay (replay_plan.hpp).
#include "natlm/record/replay_plan.hpp"

#include <algorithm>
#include <stdexcept>

#include "natlm/record/topic_catalog.hpp"

namespace natlm::record {

std::vector<ReplayItem> planReplay(const McapLog& log, const ReplayOptions& options) {
  struct Route {
    bool chosen = false;
    int domain = 0;
    std::string idl_type;
  };
  std::map<std::uint16_t, Route> routes;
  for (const auto& c : log.channels) {
    Route r;
    r.chosen = options.topics.empty() ||
               std::find(options.topics.begin(), options.topics.end(), c.topic) != options.topics.end();
    if (!r.chosen) {
      routes[c.id] = r;
      continue;
    }
    const std::string where = log.name + ": channel " + std::to_string(c.id) + " ('" + c.topic + "')";
    const McapSchemaRecord* s = log.schema(c.schema_id);
    if (s == nullptr || s->encoding != "omgidl" || c.message_encoding != "cdr")
      throw std::invalid_argument(where + ": not an omgidl schema with cdr messages");
    (void)idlText(s->name);  // throws for a type that is not natlm's
    r.idl_type = s->name;
    if (options.domain_override >= 0) {
      r.domain = options.domain_override;
    } else {
      const std::string d = c.meta("domain");
      if (d.empty()) throw std::invalid_argument(where + ": no 'domain' in its metadata (give --domain)");
      std::size_t used = 0;
      int v = -1;
      try {
        v = std::stoi(d, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != d.size() || v < 0 || v > 232)
        throw std::invalid_argument(where + ": domain '" + d + "' is not 0..232");
      const auto m = options.domain_map.find(v);
      r.domain = m == options.domain_map.end() ? v : m->second;
    }
    routes[c.id] = r;
  }
  std::vector<ReplayItem> items;
  for (std::size_t i = 0; i < log.messages.size(); ++i) {
    const auto& m = log.messages[i];
    const Route& r = routes[m.channel_id];
    if (!r.chosen) continue;
    items.push_back({i, r.domain, log.channel(m.channel_id)->topic, r.idl_type, m.log_time_ns});
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const ReplayItem& a, const ReplayItem& b) { return a.offset_ns < b.offset_ns; });
  const std::uint64_t t0 = items.empty() ? 0 : items.front().offset_ns;
  for (auto& it : items) it.offset_ns -= t0;
  return items;
}

}  // namespace natlm::record
