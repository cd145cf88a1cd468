#pragma once
// Loading module plugins (interfaces/plugin.hpp) with Boost.DLL. Errors are PluginError naming the
// library and what is wrong: not found, not loadable, a missing entry symbol, an ABI mismatch.
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "natlm/interfaces/plugin.hpp"

namespace natlm::runtime {

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One loaded plugin library. Keep it alive while any module it created exists (LoadedModule
/// does that for you).
class PluginLibrary {
 public:
  /// Loads `path`; throws PluginError.
  static std::shared_ptr<PluginLibrary> load(const std::filesystem::path& path);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  [[nodiscard]] const PluginEntry& entry() const { return *entry_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  PluginLibrary() = default;
  struct Handle;
  std::unique_ptr<Handle> handle_;
  const PluginEntry* entry_ = nullptr;
  std::filesystem::path path_;
};

/// A module and the library its code lives in; the module is destroyed before the library.
struct LoadedModule {
  std::shared_ptr<PluginLibrary> library;  // declared first: destroyed last
  std::unique_ptr<Module> module;
  LoadedModule() = default;
  LoadedModule(LoadedModule&&) noexcept = default;
  LoadedModule& operator=(LoadedModule&& other) noexcept {
    module.reset();  // the old module goes before its library can
    module = std::move(other.module);
    library = std::move(other.library);
    return *this;
  }
  ~LoadedModule() { module.reset(); }
};

/// The plugin file for `name_or_path`: an existing path as is, else libnatlm_plugin_<name>.so in
/// the first of `dirs` that has it. Throws PluginError listing the places searched.
std::filesystem::path findPlugin(const std::string& name_or_path, const std::vector<std::filesystem::path>& dirs);

/// Where plugins are looked for by default: $NATLM_PLUGIN_PATH (':'-separated), then
/// <dir of the executable>/../lib/natlm/plugins (build tree and install tree alike), then the
/// installed natlm's <prefix>/<libdir>/natlm/plugins (natlm::installedPluginDirs: the package a
/// firmware was built against with find_package, then the prefix natlm was configured with).
std::vector<std::filesystem::path> defaultPluginDirs();

/// Every plugin file (libnatlm_plugin_*.so) in `dirs`, the first of each name, as findPlugin
/// would pick it. Folders that do not exist are skipped.
std::vector<std::filesystem::path> listPlugins(const std::vector<std::filesystem::path>& dirs);

/// Creates a module from a statically linked entry (staticModules()) or, failing that, a plugin,
/// for the robot `robot`. A plugin loaded by name must declare that name.
LoadedModule createModule(const std::string& name_or_path, const std::vector<std::filesystem::path>& dirs,
                          const Config& config, const RobotIdentity& robot = {});

}  // namespace natlm::runtime
