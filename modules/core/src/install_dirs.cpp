// defaultConfigDir and the install prefixes (install_dirs.hpp). The configured prefix, datadir,
// libdir and the source and build trees are compiled in (modules/core/CMakeLists.txt); the package
// prefix of an installed natlm comes from natlm_package_prefix(), which natlmConfig.cmake compiles
// into every program that links natlm::core (a weak symbol: absent in natlm's own build tree).
#include "natlm/core/install_dirs.hpp"

#include <cstdlib>
#include <filesystem>

extern "C" const char* natlm_package_prefix() __attribute__((weak));

namespace natlm {
namespace {

namespace fs = std::filesystem;

bool holdsConfig(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "heading.yml", ec);
}

bool inside(const fs::path& file, const fs::path& dir) {
  const auto f = file.lexically_normal().string(), d = dir.lexically_normal().string();
  return !d.empty() && f.size() > d.size() && f.compare(0, d.size(), d) == 0 && f[d.size()] == '/';
}

}  // namespace

std::string programPath() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.string();
}

std::vector<std::string> installPrefixes() {
  std::vector<std::string> out;
  if (natlm_package_prefix != nullptr)
    if (const char* p = natlm_package_prefix(); p != nullptr && *p != '\0') out.emplace_back(p);
  const std::string configured = NATLM_INSTALL_PREFIX;
  bool seen = false;
  for (const auto& p : out) seen = seen || fs::path(p).lexically_normal() == fs::path(configured).lexically_normal();
  if (!seen) out.push_back(configured);
  return out;
}

std::vector<std::string> installedPluginDirs() {
  std::vector<std::string> out;
  for (const auto& p : installPrefixes())
    out.push_back((fs::path(p) / NATLM_INSTALL_LIBDIR / "natlm" / "plugins").lexically_normal().string());
  return out;
}

std::string defaultConfigDir() {
  if (const char* env = std::getenv("NATLM_CONFIG_DIR"); env != nullptr && *env != '\0') return env;
  const fs::path exe = programPath();
  if (!exe.empty()) {
    const fs::path beside = (exe.parent_path() / ".." / NATLM_INSTALL_DATADIR / "natlm" / "config").lexically_normal();
    if (holdsConfig(beside)) return beside.string();
    if (inside(exe, NATLM_BINARY_DIR)) return NATLM_SOURCE_CONFIG_DIR;
  }
  for (const auto& p : installPrefixes()) {
    const fs::path dir = (fs::path(p) / NATLM_INSTALL_DATADIR / "natlm" / "config").lexically_normal();
    if (holdsConfig(dir)) return dir.string();
  }
  if (holdsConfig(NATLM_SOURCE_CONFIG_DIR)) return NATLM_SOURCE_CONFIG_DIR;
  return (fs::path(installPrefixes().front()) / NATLM_INSTALL_DATADIR / "natlm" / "config").string();
}

}  // namespace natlm
