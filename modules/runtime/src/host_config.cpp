// HostConfig::load (host.hpp): the runtime config file.
#include <filesystem>
#include <optional>

#include "natlm/core/config.hpp"
#include "natlm/team/team_auth.hpp"
#include "natlm/runtime/host.hpp"

namespace natlm::runtime {
namespace {

std::filesystem::path relativeTo(const std::filesystem::path& base, const std::string& p) {
  const std::filesystem::path path(p);
  return path.is_absolute() ? path : (base / path).lexically_normal();
}

}  // namespace

HostConfig HostConfig::load(const std::string& path) {
  const Config c = Config::load(path);
  const auto base = std::filesystem::absolute(path).parent_path();
  HostConfig h;
  const Config robot = c.section("robot");
  h.robot.team = static_cast<std::uint8_t>(robot.integer("team", 0, 255));
  h.robot.player = static_cast<std::uint8_t>(robot.integer("player", 1, 7));
  if (robot.has("team_key")) {
    h.team_key = relativeTo(base, robot.string("team_key"));
    (void)team::loadTeamKey(Config::load(h.team_key.string()));  // a bad key fails here, naming its file
  }
  h.status_period_s = c.number("status_period_s", 0.05, 3600.0);
  if (!c.has("plugin_dirs")) throw ConfigError(c.where("plugin_dirs") + " is missing (it may be [])");
  for (const auto& d : c.strings("plugin_dirs")) h.plugin_dirs.push_back(relativeTo(base, d));
  const std::string bus = c.string("bus");
  if (bus != "dds" && bus != "inprocess")
    throw ConfigError(c.where("bus") + " must be 'dds' or 'inprocess', not '" + bus + "'");
  // The dds sections are checked with bus: inprocess too (switching the bus is a one-word edit).
  // One team number per robot: a participant's own `team:` would contradict robot.team.
  for (const char* section : {"dds", "team_dds"})
    if (c.has(section) && c.section(section).has("team"))
      throw ConfigError(c.section(section).where("team") + ": the team is robot.team here (one per robot)");
  std::optional<dds::DdsBusOptions> local, team;
  if (bus == "dds" || c.has("dds")) local = dds::DdsBusOptions::fromConfig(c.section("dds"), base.string());
  if (c.has("team_dds")) team = dds::DdsBusOptions::fromConfig(c.section("team_dds"), base.string());
  if (bus == "dds") {
    h.dds = local;
    h.dds->team = h.robot.team;
    h.verify = h.dds->verify;
    h.team_dds = team;
    if (h.team_dds) h.team_dds->team = h.robot.team;
  }
  for (const Config& item : c.sections("modules")) {
    ModuleSpec m;
    m.name = item.string("name");
    m.plugin = item.string("plugin");
    m.config = relativeTo(base, item.string("config"));
    m.rate_hz = item.number("rate_hz", 1e-6, 10000.0);
    m.budget_ms = item.numberOr("budget_ms", 0.0, 1e-6, 1e6);
    if (item.has("remap"))
      for (const Config& r : item.sections("remap")) m.remap[r.string("from")] = r.string("to");
    h.modules.push_back(std::move(m));
  }
  if (h.modules.empty()) throw ConfigError(path + ": 'modules' is empty: nothing to run");
  c.rejectUnknownKeys();
  return h;
}

}  // namespace natlm::runtime
