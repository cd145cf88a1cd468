#pragma once
// Helpers for subcommands built on Boost.Program_options: parse, print usage on --help, and turn
// option errors into a message and exit code 2.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace natlm::cli {

namespace po = boost::program_options;

/// Parses `args` against `desc`. Returns the exit code to return now (0 after --help, 2 on a usage
/// error) or nullopt to go on. `usage` is the synopsis line, e.g. "natlm locate --dataset DIR ...".
inline std::optional<int> parseOptions(const std::vector<std::string>& args, po::options_description& desc,
                                       po::variables_map& vm, const std::string& usage,
                                       const po::positional_options_description* pos = nullptr) {
  desc.add_options()("help,h", "show this help");
  try {
    auto parser = po::command_line_parser(args).options(desc);
    if (pos) parser.positional(*pos);
    po::store(parser.run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: " << usage << "\n\n" << desc << "\n";
      return 0;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "natlm: " << e.what() << "\nusage: " << usage << "\n(see --help)\n";
    return 2;
  }
  return std::nullopt;
}

}  // namespace natlm::cli

namespace natlm::cli {
/// The folder holding natlm's config files: $NATLM_CONFIG_DIR, else <prefix>/share/natlm/config next
/// to the installed binary, else the source tree's config/ (a build tree).
std::string defaultConfigDir();
}  // namespace natlm::cli
