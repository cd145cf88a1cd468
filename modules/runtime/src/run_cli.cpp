// natlm run --config FILE [--seconds S]: the host (host.hpp) as a command. Stops cleanly on
// SIGINT / SIGTERM: the loop finishes its cycle, modules and participants are torn down in order.
#include <atomic>
#include <csignal>
#include <iostream>

#include "natlm/cli/options.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/runtime/host.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop.store(true); }

int run(const std::vector<std::string>& args) {
  namespace po = natlm::cli::po;
  po::options_description desc("natlm run");
  std::string config;
  double seconds = 0.0;
  bool quiet = false;
  desc.add_options()("config,c", po::value(&config)->required(), "runtime config (config/runtime/*.yml)")(
      "seconds,s", po::value(&seconds)->default_value(0.0), "stop after this many seconds (0: until SIGINT/SIGTERM)")(
      "quiet,q", po::bool_switch(&quiet), "no status lines");
  po::variables_map vm;
  if (auto rc = natlm::cli::parseOptions(args, desc, vm, "natlm run --config FILE [--seconds S]")) return *rc;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  natlm::runtime::Host host(natlm::runtime::HostConfig::load(config));
  std::cout << "natlm run: " << host.moduleCount() << " module(s):";
  for (std::size_t i = 0; i < host.moduleCount(); ++i)
    std::cout << " " << host.moduleInfo(i).name << " " << host.moduleInfo(i).version;
  std::cout << std::endl;
  host.run(seconds, g_stop, quiet ? nullptr : &std::cout);
  std::cout << "natlm run: stopped" << (g_stop.load() ? " (signal)" : "") << std::endl;
  return 0;
}

}  // namespace

NATLM_REGISTER_COMMAND("run", "Run module plugins wired to topics (the firmware host)", run);
