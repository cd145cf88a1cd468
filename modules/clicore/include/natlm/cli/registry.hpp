#pragma once
// Subcommand registry of the natlm CLI. A module registers each subcommand once, in its *_cli.cpp:
//   NATLM_REGISTER_COMMAND("ring build", "Build a ring from a dataset's centre-spot frames", ringBuild);
// The handler gets the arguments after the command words and returns the process exit code:
// 0 success, 1 failure (bad input, a run that failed; an exception the handler lets through is
// reported and gives 1 too), 2 a usage error (kUsageError; parseOptions returns it). A command
// registered with NATLM_REGISTER_INTERNAL_COMMAND runs like any other but is not listed in the help
// or suggested (e.g. `natlm demo robot`, which `natlm demo` starts).
#include <string>
#include <vector>

namespace natlm::cli {

inline constexpr int kFailure = 1;     ///< exit code: the command ran and failed
inline constexpr int kUsageError = 2;  ///< exit code: the command line is wrong

using Handler = int (*)(const std::vector<std::string>& args);

struct Command {
  std::string name;  ///< one or two words, e.g. "locate" or "sim frames"
  std::string summary;
  Handler handler;
  bool hidden = false;  ///< internal: not in the help, never suggested
};

bool registerCommand(const char* name, const char* summary, Handler handler, bool hidden = false);
const std::vector<Command>& commands();

}  // namespace natlm::cli

#define NATLM_CLI_CONCAT2(a, b) a##b
#define NATLM_CLI_CONCAT(a, b) NATLM_CLI_CONCAT2(a, b)
#define NATLM_REGISTER_COMMAND(name, summary, handler)                            \
  [[maybe_unused]] static const bool NATLM_CLI_CONCAT(natlm_cmd_reg_, __LINE__) = \
      ::natlm::cli::registerCommand(name, summary, handler)
#define NATLM_REGISTER_INTERNAL_COMMAND(name, summary, handler)                   \
  [[maybe_unused]] static const bool NATLM_CLI_CONCAT(natlm_cmd_reg_, __LINE__) = \
      ::natlm::cli::registerCommand(name, summary, handler, true)
