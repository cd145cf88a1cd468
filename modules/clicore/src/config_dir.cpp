#include <cstdlib>
#include <filesystem>
#include <string>

#include "natlm/cli/options.hpp"

namespace natlm::cli {

std::string defaultConfigDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("NATLM_CONFIG_DIR"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "natlm" / "config";
    if (fs::exists(installed / "heading.yml")) return installed.string();
  }
  return NATLM_SOURCE_CONFIG_DIR;
}

}  // namespace natlm::cli
