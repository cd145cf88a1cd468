#pragma once
// Where natlm's config files and module plugins are, for the natlm programs, the plugins and a
// firmware linked against an installed natlm: nothing to set when natlm is installed.
#include <string>
#include <vector>

namespace natlm {

/// The folder holding natlm's config files (heading.yml, ...), the first of:
/// 1. $NATLM_CONFIG_DIR when set;
/// 2. <exe>/../<datadir>/natlm/config beside the running program (an installed natlm, or a program
///    installed into the same prefix);
/// 3. the source tree's config/ for a program of natlm's own build tree;
/// 4. <prefix>/<datadir>/natlm/config of the natlm package a program was built against
///    (find_package(natlm) compiles that prefix into it: installPrefixes());
/// 5. the same under the prefix natlm was configured with (CMAKE_INSTALL_PREFIX);
/// 6. the source tree's config/ when it is there. Steps 2 and 4-6 take a folder only if it holds heading.yml.
std::string defaultConfigDir();

/// The natlm install prefixes this program knows, most specific first: the package prefix
/// find_package(natlm) found when the program was built (empty in natlm's own build tree), then the
/// prefix natlm was configured with. Without duplicates.
std::vector<std::string> installPrefixes();

/// <prefix>/<libdir>/natlm/plugins for each of installPrefixes().
std::vector<std::string> installedPluginDirs();

/// The running program's path (/proc/self/exe); empty when it cannot be read.
std::string programPath();

}  // namespace natlm
