#include <string>

#include "natlm/cli/options.hpp"
#include "natlm/core/install_dirs.hpp"

namespace natlm::cli {

std::string defaultConfigDir() { return natlm::defaultConfigDir(); }

}  // namespace natlm::cli
