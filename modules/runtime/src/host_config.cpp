// HostConfig::load (host.hpp): the runtime config file.
#include <filesystem>

#include "natlm/core/config.hpp"
#include "natlm/runtime/host.hpp"

namespace natlm::runtime {
namespace {

std::string fieldOf(const cv::FileNode& item, const std::string& where, const char* key) {
  const cv::FileNode v = item[key];
  if (!v.isString()) throw ConfigError(where + "." + key + " missing or not a string");
  return static_cast<std::string>(v);
}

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
  h.status_period_s = c.number("status_period_s", 0.05, 3600.0);
  const cv::FileNode dirs = c.node()["plugin_dirs"];
  if (dirs.empty() || !dirs.isSeq())
    throw ConfigError(path + ": key 'plugin_dirs' missing or not a list (may be [])");
  for (const auto& d : dirs) {
    if (!d.isString()) throw ConfigError(path + ": plugin_dirs entries must be strings");
    h.plugin_dirs.push_back(relativeTo(base, static_cast<std::string>(d)));
  }
  const std::string bus = c.string("bus");
  if (bus == "dds") {
    h.dds = dds::DdsBusOptions::fromConfig(c.section("dds"), base.string());
    h.dds->team = h.robot.team;
    h.verify = h.dds->verify;
    if (c.has("team_dds")) {
      h.team_dds = dds::DdsBusOptions::fromConfig(c.section("team_dds"), base.string());
      h.team_dds->team = h.robot.team;
    }
  } else if (bus != "inprocess") {
    throw ConfigError(path + ": key 'bus' must be 'dds' or 'inprocess', not '" + bus + "'");
  }
  const cv::FileNode mods = c.node()["modules"];
  if (mods.empty() || !mods.isSeq()) throw ConfigError(path + ": key 'modules' missing or not a list");
  int i = 0;
  for (const auto& item : mods) {
    const std::string where = path + ": modules[" + std::to_string(i++) + "]";
    ModuleSpec m;
    m.name = fieldOf(item, where, "name");
    m.plugin = fieldOf(item, where, "plugin");
    m.config = relativeTo(base, fieldOf(item, where, "config"));
    const cv::FileNode rate = item["rate_hz"];
    if (!rate.isReal() && !rate.isInt()) throw ConfigError(where + ".rate_hz missing or not a number");
    m.rate_hz = static_cast<double>(rate);
    if (!(m.rate_hz > 0.0 && m.rate_hz <= 10000.0))
      throw ConfigError(where + ".rate_hz outside (0, 10000] Hz");
    if (const cv::FileNode budget = item["budget_ms"]; !budget.empty()) {
      if (!budget.isReal() && !budget.isInt()) throw ConfigError(where + ".budget_ms not a number");
      m.budget_ms = static_cast<double>(budget);
      if (!(m.budget_ms > 0.0 && m.budget_ms <= 1e6))
        throw ConfigError(where + ".budget_ms outside (0, 1e6] ms");
    }
    const cv::FileNode remap = item["remap"];
    if (!remap.empty()) {
      if (!remap.isSeq()) throw ConfigError(where + ".remap must be a list of {from, to}");
      for (const auto& r : remap)
        m.remap[fieldOf(r, where + ".remap", "from")] = fieldOf(r, where + ".remap", "to");
    }
    h.modules.push_back(std::move(m));
  }
  if (h.modules.empty()) throw ConfigError(path + ": 'modules' is empty: nothing to run");
  return h;
}

}  // namespace natlm::runtime
