// natlm run --config FILE [--seconds S]: the host (host.hpp) as a command. Stops cleanly on
// SIGINT / SIGTERM: the loop finishes its cycle, modules and participants are torn down in order.
// natlm run --list-modules: every plugin's declaration (module.hpp), without running anything.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "natlm/cli/options.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/cli/stop_signals.hpp"
#include "natlm/runtime/host.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop.store(true); }

std::string range(const natlm::ParameterInfo& p) {
  if (p.min == 0.0 && p.max == 0.0) return p.unit.empty() ? "" : std::string(p.unit);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%g..%g%s%s", p.min, p.max, p.unit.empty() ? "" : " ",
                std::string(p.unit).c_str());
  return buf;
}

void describe(const natlm::ModuleInfo& m, const std::string& where, std::ostream& out) {
  out << m.name << " " << m.version << ": " << m.summary << "\n  plugin  " << where << "\n  config  "
      << m.config << "\n";
  char buf[256];
  for (const auto* ports : {&m.inputs, &m.outputs})
    for (const natlm::PortInfo& p : *ports) {
      const std::string rate =
          p.rate_hz > 0.0 ? std::to_string(static_cast<int>(p.rate_hz + 0.5)) + " Hz" : "events";
      std::snprintf(buf, sizeof buf, "  %-6s  %-22s %-18s %-7s ", ports == &m.inputs ? "in" : "out",
                    std::string(p.topic).c_str(), std::string(p.type).c_str(), rate.c_str());
      out << buf << p.description << "\n";
    }
  for (const natlm::ParameterInfo& p : m.parameters) {
    std::snprintf(buf, sizeof buf, "  param   %-30s %-16s ", std::string(p.key).c_str(), range(p).c_str());
    out << buf << p.description << "\n";
  }
}

int listModules() {
  for (const natlm::PluginEntry* e : natlm::staticModules())
    describe(*e->info, "(linked into natlm)", std::cout);
  const auto dirs = natlm::runtime::defaultPluginDirs();
  const auto plugins = natlm::runtime::listPlugins(dirs);
  int failed = 0;
  for (const auto& path : plugins) {
    try {
      const auto lib = natlm::runtime::PluginLibrary::load(path);
      describe(*lib->entry().info, path.string(), std::cout);
    } catch (const std::exception& e) {
      std::cerr << "natlm run: " << e.what() << "\n";
      ++failed;
    }
  }
  if (plugins.empty()) {
    std::cerr << "natlm run: no plugins found in:";
    for (const auto& d : dirs) std::cerr << " " << d.string();
    std::cerr << "\n";
    return 1;
  }
  return failed == 0 ? 0 : 1;
}

int run(const std::vector<std::string>& args) {
  namespace po = natlm::cli::po;
  po::options_description desc("natlm run");
  std::string config;
  double seconds = 0.0;
  bool quiet = false, list = false;
  int domain = -1;
  std::vector<std::string> sets;
  desc.add_options()("config,c", po::value(&config), "runtime config (config/runtime/*.yml)")(
      "set", po::value(&sets)->composing(),
      "MODULE.KEY=VALUE: a value of a module's config replaced (MODULE: its name in the runtime config; "
      "KEY: a top-level key or section.key); repeatable")(
      "seconds,s", po::value(&seconds)->default_value(0.0),
      "stop after this many seconds (0: until SIGINT/SIGTERM)")("quiet,q", po::bool_switch(&quiet),
                                                                "no status lines")(
      "domain", po::value(&domain),
      "DDS domain of the robot's own participant (its team participant: the next one), [0, 231]")(
      "list-modules", po::bool_switch(&list),
      "print every plugin's declaration (inputs, outputs, parameters)");
  po::variables_map vm;
  const char* usage =
      "natlm run --config FILE [--set MODULE.KEY=VALUE]... [--domain N] [--seconds S] | natlm run "
      "--list-modules";
  if (auto rc = natlm::cli::parseOptions(args, desc, vm, usage)) return *rc;
  if (list) return listModules();
  if (config.empty()) {
    std::cerr << "natlm: the option '--config' is required\nusage: " << usage << "\n(see --help)\n";
    return 2;
  }
  natlm::cli::onStopSignals(onSignal);
  natlm::runtime::HostConfig host_config = natlm::runtime::HostConfig::load(config);
  if (vm.count("domain")) {
    if (domain < 0 || domain > 231 || !host_config.dds) {
      std::cerr << "natlm: --domain " << domain
                << ": needs a dds bus and a domain in 0..231\nusage: " << usage << "\n";
      return 2;
    }
    host_config.dds->domain_id = domain;
    if (host_config.team_dds) host_config.team_dds->domain_id = domain + 1;
  }
  for (const std::string& set : sets) {
    const auto dot = set.find('.'), eq = set.find('=');
    if (dot == std::string::npos || eq == std::string::npos || dot > eq) {
      std::cerr << "natlm: --set " << set << ": expected MODULE.KEY=VALUE\nusage: " << usage << "\n";
      return 2;
    }
    const std::string name = set.substr(0, dot), key = set.substr(dot + 1, eq - dot - 1);
    std::string value = set.substr(eq + 1);
    char* end = nullptr;
    (void)std::strtod(value.c_str(), &end);
    const bool number = !value.empty() && end != nullptr && *end == '\0';
    if (!number && !(value.size() >= 2 && value.front() == '"' && value.back() == '"'))
      value = "\"" + value + "\"";
    bool found = false;
    for (auto& m : host_config.modules)
      if (m.name == name) {
        m.overrides.emplace_back(key, value);
        found = true;
      }
    if (!found) {
      std::cerr << "natlm: --set " << set << ": " << config << " has no module named '" << name << "'\n";
      return 2;
    }
  }
  natlm::runtime::Host host(host_config);
  std::cout << "natlm run: " << host.moduleCount() << " module(s):";
  for (std::size_t i = 0; i < host.moduleCount(); ++i)
    std::cout << " " << host.moduleName(i) << " (" << host.moduleInfo(i).name << " "
              << host.moduleInfo(i).version << ")";
  std::cout << std::endl;
  host.run(seconds, g_stop, quiet ? nullptr : &std::cout);
  std::cout << "natlm run: stopped" << (g_stop.load() ? " (signal)" : "") << std::endl;
  return 0;
}

}  // namespace

NATLM_REGISTER_COMMAND("run", "Run module plugins wired to topics (the firmware host)", run);
