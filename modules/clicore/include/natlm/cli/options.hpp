#pragma once
// Helpers for subcommands built on Boost.Program_options: parse, print usage on --help, and turn
// option errors into a message and exit code 2 (kUsageError, registry.hpp).
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "natlm/cli/registry.hpp"
#include "natlm/core/nearest.hpp"

namespace natlm::cli {

namespace po = boost::program_options;

/// Parses `args` against `desc`. Returns the exit code to return now (0 after --help, 2 on a usage
/// error: an unknown option, with the nearest known one, a missing or malformed value, or an
/// argument that is no option when `pos` takes none) or nullopt to go on. `usage` is the synopsis
/// line, e.g. "natlm locate --dataset DIR ...".
inline std::optional<int> parseOptions(const std::vector<std::string>& args, po::options_description& desc,
                                       po::variables_map& vm, const std::string& usage,
                                       const po::positional_options_description* pos = nullptr) {
  desc.add_options()("help,h", "show this help");
  const auto fail = [&](const std::string& why) {
    std::cerr << "natlm: " << why << "\nusage: " << usage << "\n(see --help)\n";
    return std::optional<int>(kUsageError);
  };
  try {
    auto parser = po::command_line_parser(args).options(desc);
    if (pos) parser.positional(*pos);
    const po::parsed_options parsed = parser.run();
    if (!pos) {
      const auto stray = po::collect_unrecognized(parsed.options, po::include_positional);
      if (!stray.empty()) return fail("unexpected argument '" + stray.front() + "' (options start with --)");
    }
    po::store(parsed, vm);
    if (vm.count("help")) {
      std::cout << "usage: " << usage << "\n\n" << desc << "\n";
      return 0;
    }
    po::notify(vm);
  } catch (const po::unknown_option& e) {
    std::vector<std::string> known;
    for (const auto& o : desc.options())
      if (!o->long_name().empty()) known.push_back("--" + o->long_name());
    const std::string near = nearestWord(e.get_option_name(), known);
    return fail(std::string(e.what()) + (near.empty() ? "" : "; did you mean '" + near + "'?"));
  } catch (const po::error& e) {
    return fail(e.what());
  }
  return std::nullopt;
}

}  // namespace natlm::cli

namespace natlm::cli {
/// The folder holding natlm's config files: natlm::defaultConfigDir() (natlm/core/install_dirs.hpp:
/// $NATLM_CONFIG_DIR, the installed share/natlm/config, the source tree's config/ in a build tree).
std::string defaultConfigDir();
}  // namespace natlm::cli
