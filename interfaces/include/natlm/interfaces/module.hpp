#pragma once
// The module contract a host framework sees (architecture.md, "Layers", 2). A module declares its
// inputs, outputs and parameters in one ModuleInfo block, is constructed from its config file
// (natlm::Config: a missing or out-of-range key throws ConfigError there), subscribes its inputs in
// connect() and does its work in tick(), which the host calls at the module's rate.
// The same class links statically or loads as a plugin: see plugin.hpp, NATLM_REGISTER_MODULE.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "natlm/interfaces/bus.hpp"

namespace natlm {

class Config;

/// One input or output: the topic name the module uses (the host may remap it) and the
/// representation it carries (RepresentationName<T>::value).
struct PortInfo {
  std::string topic;
  std::string type;
  std::string description;
};

/// One parameter of the module's config file, with its unit and accepted range.
struct ParameterInfo {
  std::string key;
  std::string unit;
  double min = 0.0;
  double max = 0.0;
  std::string description;
};

struct ModuleInfo {
  std::string name;     ///< e.g. "heading"
  std::string version;  ///< semantic version of the module, e.g. "0.1.0"
  std::vector<PortInfo> inputs;
  std::vector<PortInfo> outputs;
  std::vector<ParameterInfo> parameters;
};

template <class T>
PortInfo port(std::string topic, std::string description) {
  return PortInfo{std::move(topic), std::string(RepresentationName<T>::value), std::move(description)};
}

class Module {
 public:
  virtual ~Module() = default;
  Module() = default;
  Module(const Module&) = delete;
  Module& operator=(const Module&) = delete;

  [[nodiscard]] virtual const ModuleInfo& info() const = 0;
  /// Called once before the first tick: subscribe the inputs (callbacks store what tick() needs).
  virtual void connect(Bus& bus) = 0;
  /// Called at the module's rate on the host's thread; `now_us` is the host clock in microseconds.
  /// Publishes outputs on `bus`. Allocates nothing after the first calls.
  virtual void tick(Bus& bus, std::int64_t now_us) = 0;
};

}  // namespace natlm
