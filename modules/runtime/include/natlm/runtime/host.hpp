#pragma once
// The natlm host: reads a config naming the module plugins to load, their config files, rates and
// topic wiring; runs them on one thread over a HybridBus (in-process + Fast DDS); prints a status
// line per period. `natlm run --config FILE` is this class; docs/embedding.md shows how a
// firmware does the same with its own loop.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "natlm/dds/dds_bus.hpp"
#include "natlm/runtime/config_overrides.hpp"
#include "natlm/runtime/plugin_library.hpp"

namespace natlm::runtime {

struct ModuleSpec {
  std::string name;              ///< instance name (status lines, errors)
  std::string plugin;            ///< plugin name (libnatlm_plugin_<name>.so) or a path
  std::filesystem::path config;  ///< the module's own config file
  double rate_hz = 30.0;         ///< tick rate, Hz
  /// Time one tick may take, ms (`budget_ms`, optional; default the tick period 1 / rate_hz): longer
  /// ticks are counted as over budget in the status line and in Host::timing.
  double budget_ms = 0.0;
  std::map<std::string, std::string, std::less<>> remap;  ///< module topic -> system topic
  /// Values of `config` replaced on load (config_overrides.hpp): set by a program that runs the same
  /// robot config for several robots or runs (natlm demo), not read from the file.
  ConfigOverrides overrides;
};

struct HostConfig {
  RobotIdentity robot;                             ///< `robot: {team, player}`: handed to every module
  std::filesystem::path team_key;                  ///< `robot.team_key`: the team channel's key file (empty: demo key)
  std::vector<std::filesystem::path> plugin_dirs;  ///< searched before defaultPluginDirs()
  double status_period_s = 1.0;
  std::optional<dds::DdsBusOptions> dds;       ///< none: in-process only
  std::optional<dds::DdsBusOptions> team_dds;  ///< participant for natlm/team/* topics (optional)
  VerifyContext verify;                        ///< in-process checks (known players, ...)
  std::vector<ModuleSpec> modules;

  /// Reads config/runtime/*.yml (keys documented in config/runtime/robot.yml); relative paths are
  /// relative to the file. Throws ConfigError naming the file and key.
  static HostConfig load(const std::string& path);
};

/// What one module's ticks cost, wall time on the host's thread (Host::timing).
struct ModuleTiming {
  std::uint64_t ticks = 0;        ///< ticks so far
  double mean_us = 0.0;           ///< mean duration of a tick
  double max_us = 0.0;            ///< longest tick
  std::uint64_t over_budget = 0;  ///< ticks longer than the module's budget_ms
  double budget_us = 0.0;         ///< that budget
};

class Host {
 public:
  explicit Host(const HostConfig& config);
  ~Host();
  Host(const Host&) = delete;
  Host& operator=(const Host&) = delete;

  /// Ticks every module at its rate until `stop` is set or `seconds` passed (<= 0: no limit),
  /// delivering DDS samples in between, on the system clock. Writes a status line per period to
  /// `status` (if set), and once the wiring notes and any input on which nothing arrived in the
  /// first status period.
  void run(double seconds, const std::atomic<bool>& stop, std::ostream* status);

  /// One step of a caller's own loop (simulated time, a firmware's cycle): ticks, in config order,
  /// every module whose next tick is due at `now_us` (the host clock, microseconds, never going
  /// back), then delivers the DDS samples that arrived. The first call starts every module's clock.
  void step(std::int64_t now_us);

  [[nodiscard]] Bus& bus();
  /// The robot's own DDS participant and the team's (nullptr when the config has none): for
  /// waiting on discovery or acknowledgments.
  [[nodiscard]] dds::DdsBus* ddsBus() { return remote_.get(); }
  [[nodiscard]] dds::DdsBus* teamBus() { return team_.get(); }
  [[nodiscard]] std::size_t moduleCount() const;
  [[nodiscard]] const ModuleInfo& moduleInfo(std::size_t i) const;
  /// Module i's instance name (`name:` in the config).
  [[nodiscard]] const std::string& moduleName(std::size_t i) const;
  /// What the wiring leaves to others, one line each: an input that no module of this host
  /// publishes (the firmware, or another process over DDS, must).
  [[nodiscard]] const std::vector<std::string>& wiringNotes() const { return wiring_notes_; }
  /// Module i's tick costs since the host started.
  [[nodiscard]] ModuleTiming timing(std::size_t i) const;
  /// One status line: per topic, samples/s published and received, drops, deadline misses, latency;
  /// per module, the mean and longest tick since the last line and the ticks over its budget.
  [[nodiscard]] std::string statusLine(double elapsed_s, double period_s);

 private:
  struct Instance;
  // Destruction order matters: the buses (holding callbacks whose code lives in the plugins) go
  // first, then the modules, then the plugin libraries (inside instances_).
  std::vector<std::unique_ptr<Instance>> instances_;
  std::unique_ptr<InProcessBus> local_;
  std::unique_ptr<dds::DdsBus> remote_;
  std::unique_ptr<dds::DdsBus> team_;
  std::unique_ptr<Bus> bus_;
  std::map<std::string, TopicStats, std::less<>> last_stats_;
  std::vector<std::string> wiring_notes_;
  HostConfig config_;
};

}  // namespace natlm::runtime
