// natlm: the command-line tool. Subcommands come from the modules (see registry.hpp).
#include <algorithm>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "natlm/cli/registry.hpp"

namespace {

void usage() {
  std::cout << "natlm — heading from natural landmarks on the horizon\n\nusage: natlm <command> [options]\n\n"
               "commands:\n";
  auto cmds = natlm::cli::commands();
  std::sort(cmds.begin(), cmds.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& c : cmds)
    std::cout << "  " << c.name << std::string(c.name.size() < 16 ? 16 - c.name.size() : 1, ' ') << c.summary
              << "\n";
  std::cout << "\n'natlm <command> --help' describes a command's options.\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    usage();
    return args.empty() ? 2 : 0;
  }
  // Longest match first: "sim frames" before "sim".
  const natlm::cli::Command* best = nullptr;
  std::size_t bestWords = 0;
  for (const auto& c : natlm::cli::commands()) {
    std::vector<std::string> words;
    std::size_t s = 0;
    while (s <= c.name.size()) {
      const auto e = c.name.find(' ', s);
      words.push_back(c.name.substr(s, e == std::string::npos ? std::string::npos : e - s));
      if (e == std::string::npos) break;
      s = e + 1;
    }
    if (words.size() > args.size() || words.size() <= bestWords) continue;
    if (std::equal(words.begin(), words.end(), args.begin())) {
      best = &c;
      bestWords = words.size();
    }
  }
  if (!best) {
    std::cerr << "natlm: unknown command '" << args[0] << "'\n\n";
    usage();
    return 2;
  }
  try {
    return best->handler(std::vector<std::string>(args.begin() + static_cast<long>(bestWords), args.end()));
  } catch (const std::exception& e) {
    std::cerr << "natlm " << best->name << ": error: " << e.what() << "\n";
    return 1;
  }
}
