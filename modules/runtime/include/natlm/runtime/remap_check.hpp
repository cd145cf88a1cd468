#pragma once
// A remap that names no topic of its module (`from: inn` for a module that reads `in`) wires nothing
// and would leave a dead topic: a host checks every module's remaps against the ports the module
// declares, once the module exists.
#include <string>

#include "natlm/interfaces/module.hpp"
#include "natlm/runtime/host.hpp"

namespace natlm::runtime {

/// Throws ConfigError when a `from` of `spec.remap` is none of the topics `info` lists as inputs or
/// outputs, naming `where` (e.g. "demo_local.yml: modules[1]"), the topic, the nearest declared topic
/// and all of them.
void checkRemaps(const ModuleSpec& spec, const ModuleInfo& info, const std::string& where);

}  // namespace natlm::runtime
