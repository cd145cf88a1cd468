#include "natlm/cli/registry.hpp"

namespace natlm::cli {
namespace {
std::vector<Command>& table() {
  static std::vector<Command> t;
  return t;
}
}  // namespace

bool registerCommand(const char* name, const char* summary, Handler handler, bool hidden) {
  table().push_back({name, summary, handler, hidden});
  return true;
}

const std::vector<Command>& commands() { return table(); }

}  // namespace natlm::cli
