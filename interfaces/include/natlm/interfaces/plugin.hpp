#pragma once
// The plugin ABI: how a module library tells a host what it holds. One registration line, the last
// line of the module's .cpp, naming the class and its declaration (module.hpp):
//
//   NATLM_REGISTER_MODULE(natlm::heading::HeadingModule, natlm::heading::kHeadingModule);
//
// Built into a host statically, the line adds the module to natlm::staticModules(). Built as a
// shared-library plugin (compile definition NATLM_BUILDING_PLUGIN, see
// cmake/NatlmPlugin.cmake) it exports two Boost.DLL aliases instead:
//   natlm_plugin_abi    -> std::uint32_t()            checked first, layout-independent
//   natlm_plugin_entry  -> const natlm::PluginEntry*() the factory
// natlm::runtime::PluginLibrary loads them and fails with a clear error for a missing library, a
// missing symbol or an ABI mismatch. Host and plugin must be built by the same compiler and
// standard library (the entry passes C++ types); kPluginAbiVersion changes whenever Module, Bus,
// Config or a representation changes layout.
#include <cstdint>
#include <memory>
#include <vector>

#include "natlm/interfaces/module.hpp"

namespace natlm {

/// Changes whenever Module, Bus, Config, PluginEntry or a representation changes layout.
inline constexpr std::uint32_t kPluginAbiVersion = 4;

struct PluginEntry {
  std::uint32_t abi_version;  ///< first member, never moves
  const ModuleInfo* info;     ///< the module's declaration: name, version, ports, parameters
  std::unique_ptr<Module> (*create)(const Config& config, const RobotIdentity& robot);
};

/// Modules linked into this executable (registered by NATLM_REGISTER_MODULE without
/// NATLM_BUILDING_PLUGIN).
inline std::vector<const PluginEntry*>& staticModules() {
  static std::vector<const PluginEntry*> modules;
  return modules;
}
inline bool registerStaticModule(const PluginEntry* entry) {
  staticModules().push_back(entry);
  return true;
}

}  // namespace natlm

// Tests build a plugin with a wrong ABI on purpose by defining NATLM_PLUGIN_ABI_OVERRIDE.
#ifdef NATLM_PLUGIN_ABI_OVERRIDE
#define NATLM_PLUGIN_ABI_VALUE static_cast<std::uint32_t>(NATLM_PLUGIN_ABI_OVERRIDE)
#else
#define NATLM_PLUGIN_ABI_VALUE ::natlm::kPluginAbiVersion
#endif

// Everything the macro defines has internal linkage (unnamed namespace), so several modules can be
// linked into one executable without clashing.
#define NATLM_PLUGIN_DEFINE_ENTRY(Class, declaration)                                                \
  namespace {                                                                                        \
  namespace natlm_plugin_detail {                                                                    \
  std::unique_ptr<::natlm::Module> create(const ::natlm::Config& c, const ::natlm::RobotIdentity& r) { \
    return std::make_unique<Class>(c, r);                                                            \
  }                                                                                                  \
  const ::natlm::PluginEntry kEntry{NATLM_PLUGIN_ABI_VALUE, &(declaration), &create};               \
  }                                                                                                  \
  }

#ifdef NATLM_BUILDING_PLUGIN
#include <boost/dll/alias.hpp>
// Alias names must differ from the function names (Boost.DLL: the same name compiles, then crashes).
#define NATLM_REGISTER_MODULE(Class, declaration)                                                    \
  NATLM_PLUGIN_DEFINE_ENTRY(Class, declaration)                                                      \
  namespace {                                                                                        \
  namespace natlm_plugin_detail {                                                                    \
  std::uint32_t abiVersion() { return NATLM_PLUGIN_ABI_VALUE; }                                      \
  const ::natlm::PluginEntry* entry() { return &kEntry; }                                            \
  }                                                                                                  \
  }                                                                                                  \
  BOOST_DLL_ALIAS(natlm_plugin_detail::abiVersion, natlm_plugin_abi)                                 \
  BOOST_DLL_ALIAS(natlm_plugin_detail::entry, natlm_plugin_entry)
#else
#define NATLM_REGISTER_MODULE(Class, declaration)                                                    \
  NATLM_PLUGIN_DEFINE_ENTRY(Class, declaration)                                                      \
  namespace {                                                                                        \
  namespace natlm_plugin_detail {                                                                    \
  [[maybe_unused]] const bool kRegistered = ::natlm::registerStaticModule(&kEntry);                  \
  }                                                                                                  \
  }
#endif
