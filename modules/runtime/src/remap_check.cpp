// checkRemaps (remap_check.hpp).
#include "natlm/runtime/remap_check.hpp"

#include <vector>

#include "natlm/core/error.hpp"
#include "natlm/core/nearest.hpp"

namespace natlm::runtime {

void checkRemaps(const ModuleSpec& spec, const ModuleInfo& info, const std::string& where) {
  std::vector<std::string> topics;
  for (const auto& p : info.inputs) topics.emplace_back(p.topic);
  for (const auto& p : info.outputs) topics.emplace_back(p.topic);
  for (const auto& [from, to] : spec.remap) {
    bool known = false;
    for (const auto& t : topics) known = known || t == from;
    if (known) continue;
    std::string list;
    for (const auto& t : topics) list += (list.empty() ? "" : ", ") + t;
    throw ConfigError(where + ".remap: 'from: " + from + "' is not a topic of module '" + spec.name + "' (plugin " +
                      spec.plugin + ")" +
                      (topics.empty() ? std::string(": it declares none")
                                      : "; nearest: '" + nearestWord(from, topics) + "', all: " + list));
  }
}

}  // namespace natlm::runtime
