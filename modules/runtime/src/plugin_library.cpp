// Plugin loading with Boost.DLL (plugin_library.hpp).
#include "natlm/runtime/plugin_library.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "natlm/core/install_dirs.hpp"

namespace natlm::runtime {

struct PluginLibrary::Handle {
  boost::dll::shared_library lib;
};

PluginLibrary::~PluginLibrary() = default;

std::shared_ptr<PluginLibrary> PluginLibrary::load(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw PluginError("plugin library not found: " + path.string());
  std::shared_ptr<PluginLibrary> p(new PluginLibrary());
  p->path_ = path;
  p->handle_ = std::make_unique<Handle>();
  boost::dll::fs::error_code ec;
  p->handle_->lib.load(path, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local, ec);
  if (ec) throw PluginError("plugin library " + path.string() + " could not be loaded: " + ec.message());
  auto& lib = p->handle_->lib;
  if (!lib.has("natlm_plugin_abi") || !lib.has("natlm_plugin_entry"))
    throw PluginError(
        "plugin library " + path.string() +
        " has no natlm entry point (symbols natlm_plugin_abi / natlm_plugin_entry): "
        "is NATLM_REGISTER_MODULE the last line of its module and was it built with natlm_add_plugin?");
  // The ABI number first: it is a plain function whatever else changed.
  const std::uint32_t abi = lib.get_alias<std::uint32_t()>("natlm_plugin_abi")();
  if (abi != kPluginAbiVersion) {
    std::ostringstream s;
    s << "plugin library " << path.string() << " was built for natlm plugin ABI " << abi
      << ", this host speaks ABI " << kPluginAbiVersion << ": rebuild the plugin against this natlm";
    throw PluginError(s.str());
  }
  p->entry_ = lib.get_alias<const PluginEntry*()>("natlm_plugin_entry")();
  if (p->entry_ == nullptr || p->entry_->create == nullptr || p->entry_->info == nullptr ||
      p->entry_->abi_version != kPluginAbiVersion)
    throw PluginError("plugin library " + path.string() + " returned an invalid entry");
  return p;
}

std::filesystem::path findPlugin(const std::string& name_or_path,
                                 const std::vector<std::filesystem::path>& dirs) {
  const std::filesystem::path direct(name_or_path);
  if (name_or_path.find('/') != std::string::npos || direct.extension() == ".so") {
    if (!std::filesystem::exists(direct)) throw PluginError("plugin library not found: " + name_or_path);
    return direct;
  }
  const std::string file = "libnatlm_plugin_" + name_or_path + ".so";
  std::string searched;
  for (const auto& d : dirs) {
    const auto candidate = d / file;
    if (std::filesystem::exists(candidate)) return candidate;
    searched += "\n  " + candidate.string();
  }
  throw PluginError("plugin '" + name_or_path + "' not found; looked for:" +
                    (searched.empty() ? std::string(" (no plugin dirs)") : searched));
}

std::vector<std::filesystem::path> defaultPluginDirs() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("NATLM_PLUGIN_PATH")) {
    std::stringstream s(env);
    std::string item;
    while (std::getline(s, item, ':'))
      if (!item.empty()) dirs.emplace_back(item);
  }
  boost::dll::fs::error_code ec;
  const auto exe = boost::dll::program_location(ec);
  if (!ec) {
    const auto prefix = std::filesystem::path(exe).parent_path() / "..";
    dirs.push_back((prefix / "lib" / "natlm" / "plugins").lexically_normal());  // build tree
#ifdef NATLM_INSTALL_LIBDIR
    if (std::string(NATLM_INSTALL_LIBDIR) != "lib")  // an install tree, e.g. lib/x86_64-linux-gnu
      dirs.push_back((prefix / NATLM_INSTALL_LIBDIR / "natlm" / "plugins").lexically_normal());
#endif
  }
  // The installed natlm's: a firmware built against it (find_package), or natlm's configured prefix.
  for (const auto& d : installedPluginDirs()) {
    const std::filesystem::path p(d);
    if (std::find(dirs.begin(), dirs.end(), p) == dirs.end()) dirs.push_back(p);
  }
  return dirs;
}

std::vector<std::filesystem::path> listPlugins(const std::vector<std::filesystem::path>& dirs) {
  std::vector<std::filesystem::path> found;
  std::vector<std::string> names;
  for (const auto& d : dirs) {
    std::error_code ec;
    if (!std::filesystem::is_directory(d, ec)) continue;
    std::vector<std::filesystem::path> here;
    for (const auto& e : std::filesystem::directory_iterator(d, ec)) {
      const std::string f = e.path().filename().string();
      if (f.starts_with("libnatlm_plugin_") && f.ends_with(".so")) here.push_back(e.path());
    }
    std::sort(here.begin(), here.end());
    for (const auto& path : here) {  // the first folder that has a name wins, as in findPlugin
      const std::string f = path.filename().string();
      if (std::find(names.begin(), names.end(), f) != names.end()) continue;
      names.push_back(f);
      found.push_back(path);
    }
  }
  return found;
}

LoadedModule createModule(const std::string& name_or_path, const std::vector<std::filesystem::path>& dirs,
                          const Config& config, const RobotIdentity& robot) {
  LoadedModule m;
  for (const PluginEntry* e : staticModules()) {
    if (name_or_path == e->info->name) {
      m.module = e->create(config, robot);
      return m;
    }
  }
  m.library = PluginLibrary::load(findPlugin(name_or_path, dirs));
  const ModuleInfo& info = *m.library->entry().info;
  // Loaded by name, the file must hold the module of that name (a renamed or mixed-up library).
  if (name_or_path.find('/') == std::string::npos && !name_or_path.ends_with(".so") &&
      info.name != name_or_path)
    throw PluginError("plugin library " + m.library->path().string() + " holds module '" +
                      std::string(info.name) + "', not '" + name_or_path + "'");
  m.module = m.library->entry().create(config, robot);
  return m;
}

}  // namespace natlm::runtime
