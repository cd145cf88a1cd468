#pragma once
// The module contract a host framework sees (architecture.md, "Layers", 2). A module declares what
// it reads, writes and loads in one ModuleInfo block at the top of its header:
//
//   inline constexpr PortInfo kHeadingInputs[] = {
//       port<CameraFrame>("natlm/camera", 30.0, "camera frame with the kinematic horizon")};
//   inline constexpr PortInfo kHeadingOutputs[] = {
//       port<HeadingLikelihood>("natlm/heading", 30.0, "distribution over the centre-heading")};
//   inline constexpr ParameterInfo kHeadingParameters[] = {{"method", "", 0, 0, "binning | xcorr |
//   default"}}; inline constexpr ModuleInfo kHeadingModule{"heading", "0.2.0", "heading likelihood per camera
//   frame",
//                                              "runtime/heading.yml", kHeadingInputs, kHeadingOutputs,
//                                              kHeadingParameters};
//
// The declaration is a compile-time constant: a host lists it without constructing the module
// (`natlm run --list-modules`), the registration takes the module's name and version from it
// (plugin.hpp, NATLM_REGISTER_MODULE), and the host checks its wiring against it (a remap of a
// topic the module does not declare, an input no module publishes).
// The module is constructed from its config file (natlm::Config: a missing or out-of-range key
// throws ConfigError there), subscribes its inputs in connect() and does its work in tick(), which
// the host calls at the module's rate.
#include <cstdint>
#include <span>
#include <string_view>

#include "natlm/interfaces/bus.hpp"

namespace natlm {

class Config;

/// One input or output: the topic name the module uses (a host may remap it), the representation
/// it carries (RepresentationName<T>::value) and its rate.
struct PortInfo {
  std::string_view topic;
  std::string_view type;
  double rate_hz = 0.0;  ///< inputs: the rate the module expects; outputs: at most; 0 = on events
  std::string_view description;
};

/// One parameter of the module's config file, with its unit and accepted range ("" and 0, 0 for a
/// string or a path; a key inside a section is written section.key).
struct ParameterInfo {
  std::string_view key;
  std::string_view unit;
  double min = 0.0;
  double max = 0.0;
  std::string_view description;
};

struct ModuleInfo {
  std::string_view name;     ///< e.g. "heading": also the plugin's name, libnatlm_plugin_<name>.so
  std::string_view version;  ///< semantic version of the module, e.g. "0.2.0"
  std::string_view summary;  ///< one line: what it does
  std::string_view config;   ///< its shipped config file, relative to the config folder
  std::span<const PortInfo> inputs;
  std::span<const PortInfo> outputs;
  std::span<const ParameterInfo> parameters;
};

template <class T>
constexpr PortInfo port(std::string_view topic, double rate_hz, std::string_view description) {
  return PortInfo{topic, RepresentationName<T>::value, rate_hz, description};
}

/// Who a module runs for: the robot's team and player number, set once per robot in its host
/// config (`robot:`), never in each module's file.
struct RobotIdentity {
  std::uint8_t team = 0;    ///< 0..255
  std::uint8_t player = 1;  ///< 1..7
};

class Module {
 public:
  virtual ~Module() = default;
  Module() = default;
  Module(const Module&) = delete;
  Module& operator=(const Module&) = delete;

  /// The module's declaration (the constant at the top of its header).
  [[nodiscard]] virtual const ModuleInfo& info() const = 0;
  /// Called once before the first tick: subscribe the inputs (callbacks store what tick() needs).
  virtual void connect(Bus& bus) = 0;
  /// Called at the module's rate on the host's thread; `now_us` is the host clock in microseconds.
  /// Publishes outputs on `bus`. Allocates nothing after the first calls.
  virtual void tick(Bus& bus, std::int64_t now_us) = 0;
};

}  // namespace natlm
