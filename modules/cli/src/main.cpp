// natlm: the command-line tool. Subcommands come from the modules (see registry.hpp); conventions
// (help, groups, suggestions, exit codes) in docs/cli.md.
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "natlm/cli/registry.hpp"
#include "natlm/core/nearest.hpp"

namespace {

using natlm::cli::Command;

std::vector<std::string> wordsOf(const std::string& name) {
  std::vector<std::string> words;
  std::size_t s = 0;
  while (true) {
    const auto e = name.find(' ', s);
    words.push_back(name.substr(s, e == std::string::npos ? std::string::npos : e - s));
    if (e == std::string::npos) break;
    s = e + 1;
  }
  return words;
}

std::vector<const Command*> visible(const std::string& group = "") {
  std::vector<const Command*> out;
  for (const auto& c : natlm::cli::commands())
    if (!c.hidden && (group.empty() || wordsOf(c.name).front() == group)) out.push_back(&c);
  std::sort(out.begin(), out.end(), [](const Command* a, const Command* b) { return a->name < b->name; });
  return out;
}

void listCommands(std::ostream& out, const std::vector<const Command*>& cmds) {
  std::size_t width = 0;
  for (const auto* c : cmds) width = std::max(width, c->name.size());
  for (const auto* c : cmds)
    out << "  " << c->name << std::string(width + 2 - c->name.size(), ' ') << c->summary << "\n";
}

void usage(std::ostream& out) {
  out << "natlm " NATLM_VERSION
         " - heading from natural landmarks on the horizon\n\n"
         "usage: natlm <command> [options]\n"
         "       natlm help <command>     a command's options (also: natlm <command> --help)\n"
         "       natlm --version\n\ncommands:\n";
  listCommands(out, visible());
  out << "\nexit codes: 0 success, 1 failure (bad input or a run that failed), 2 usage error (an unknown\n"
         "command or option, a missing value, an unexpected argument). docs/cli.md\n";
}

/// The command named by the longest prefix of `args` (hidden ones too), and its word count.
const Command* match(const std::vector<std::string>& args, std::size_t& used) {
  const Command* best = nullptr;
  used = 0;
  for (const auto& c : natlm::cli::commands()) {
    const auto words = wordsOf(c.name);
    if (words.size() > args.size() || words.size() <= used) continue;
    if (std::equal(words.begin(), words.end(), args.begin())) {
      best = &c;
      used = words.size();
    }
  }
  return best;
}

/// "unknown command": with the nearest visible command, if one is near enough to be a misspelling.
int unknownCommand(const std::vector<std::string>& args) {
  std::string typed_best, best;
  int best_d = 0;
  for (const auto* c : visible()) {
    const auto n = wordsOf(c->name).size();
    std::string typed;
    for (std::size_t i = 0; i < std::min(n, args.size()); ++i) typed += (i ? " " : "") + args[i];
    const int d = natlm::editDistance(typed, c->name);
    if (best.empty() || d < best_d) {
      best = c->name;
      best_d = d;
      typed_best = typed;
    }
  }
  const std::string shown =
      args.size() >= 2 && typed_best.find(' ') != std::string::npos ? typed_best : args[0];
  std::cerr << "natlm: unknown command '" << shown << "'";
  if (!best.empty() && best_d <= std::max<int>(2, static_cast<int>(best.size()) / 3))
    std::cerr << "; did you mean 'natlm " << best << "'?";
  std::cerr << "\n(natlm --help lists the commands)\n";
  return natlm::cli::kUsageError;
}

bool isHelp(const std::string& a) { return a == "--help" || a == "-h"; }

/// `natlm ring`, `natlm ring --help`: the group's commands (a usage error without --help).
int group(const std::vector<std::string>& args, const std::vector<const Command*>& members) {
  const bool asked = args.size() == 2 && isHelp(args[1]);
  std::ostream& out = asked ? std::cout : std::cerr;
  out << "usage: natlm " << args[0] << " <command> [options]\n\ncommands:\n";
  listCommands(out, members);
  out << "\n'natlm " << args[0] << " <command> --help' describes a command's options.\n";
  return asked ? 0 : natlm::cli::kUsageError;
}

int dispatch(const std::vector<std::string>& args) {
  std::size_t used = 0;
  const Command* cmd = match(args, used);
  if (cmd == nullptr) {
    const auto members = visible(args[0]);
    if (!members.empty() && (args.size() == 1 || (args.size() == 2 && isHelp(args[1]))))
      return group(args, members);
    return unknownCommand(args);
  }
  try {
    return cmd->handler(std::vector<std::string>(args.begin() + static_cast<long>(used), args.end()));
  } catch (const std::exception& e) {
    std::cerr << "natlm " << cmd->name << ": error: " << e.what() << "\n";
    return natlm::cli::kFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    usage(std::cerr);
    return natlm::cli::kUsageError;
  }
  if (args.size() == 1 && (isHelp(args[0]) || args[0] == "help")) {
    usage(std::cout);
    return 0;
  }
  if (args[0] == "--version" || args[0] == "-V") {
    if (args.size() != 1) {
      std::cerr << "natlm: unexpected argument '" << args[1] << "' after --version\n";
      return natlm::cli::kUsageError;
    }
    std::cout << "natlm " NATLM_VERSION "\n";
    return 0;
  }
  if (args[0] == "help") {  // natlm help CMD...: the command's --help (or the group's list)
    std::vector<std::string> rest(args.begin() + 1, args.end());  // (not empty: natlm help alone is above)
    std::size_t used = 0;
    const Command* cmd = match(rest, used);
    if (cmd != nullptr && used == rest.size()) {
      rest.push_back("--help");
      return dispatch(rest);
    }
    if (cmd == nullptr && rest.size() == 1 && !visible(rest[0]).empty())
      return group({rest[0], "--help"}, visible(rest[0]));
    return unknownCommand(rest);
  }
  if (args[0].rfind("-", 0) == 0) {
    std::cerr << "natlm: unknown option '" << args[0] << "' (natlm --help, natlm --version)\n";
    return natlm::cli::kUsageError;
  }
  return dispatch(args);
}
