#pragma once
// Subcommand registry of the natlm CLI. A module registers each subcommand once, in its *_cli.cpp:
//   NATLM_REGISTER_COMMAND("ring build", "Build a ring from a dataset's centre-spot frames", ringBuild);
// The handler gets the arguments after the command words and returns the process exit code.
#include <string>
#include <vector>

namespace natlm::cli {

using Handler = int (*)(const std::vector<std::string>& args);

struct Command {
  std::string name;  ///< one or two words, e.g. "locate" or "sim frames"
  std::string summary;
  Handler handler;
};

bool registerCommand(const char* name, const char* summary, Handler handler);
const std::vector<Command>& commands();

}  // namespace natlm::cli

#define NATLM_CLI_CONCAT2(a, b) a##b
#define NATLM_CLI_CONCAT(a, b) NATLM_CLI_CONCAT2(a, b)
#define NATLM_REGISTER_COMMAND(name, summary, handler)                            \
  [[maybe_unused]] static const bool NATLM_CLI_CONCAT(natlm_cmd_reg_, __LINE__) = \
      ::natlm::cli::registerCommand(name, summary, handler)
