// Config values replaced on load (config_overrides.hpp).
#include "natlm/runtime/config_overrides.hpp"

#include <fstream>
#include <sstream>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"

namespace natlm::runtime {
namespace {

std::size_t indentOf(const std::string& line) { return line.find_first_not_of(' '); }

bool isKeyLine(const std::string& line, std::size_t indent, const std::string& key) {
  return indentOf(line) == indent && line.compare(indent, key.size() + 1, key + ":") == 0;
}

}  // namespace

std::string applyOverrides(const std::string& yaml, const ConfigOverrides& overrides,
                           const std::string& origin) {
  std::vector<std::string> lines;
  {
    std::istringstream in(yaml);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  for (const auto& [dotted, value] : overrides) {
    const auto dot = dotted.find('.');
    const std::string section = dot == std::string::npos ? "" : dotted.substr(0, dot);
    const std::string key = dot == std::string::npos ? dotted : dotted.substr(dot + 1);
    bool done = false;
    bool in_section = section.empty();
    std::size_t indent = 0;
    for (std::string& l : lines) {
      if (!section.empty()) {
        if (isKeyLine(l, 0, section)) {
          in_section = true;
          continue;
        }
        const std::size_t i = indentOf(l);
        if (in_section && i == 0 && l[0] != '#') in_section = false;  // the next top-level key
        if (!in_section || i == std::string::npos || i == 0) continue;
        if (indent == 0) indent = i;  // the section's indentation: its first key's
      }
      if (in_section && isKeyLine(l, indent, key)) {
        l = l.substr(0, indent) + key + ": " + value;
        done = true;
        break;
      }
    }
    if (!done)
      throw ConfigError(origin + ": key '" + dotted + "' to override is not written on a line of its own");
  }
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

Config loadWithOverrides(const std::string& path, const ConfigOverrides& overrides) {
  if (overrides.empty()) return Config::load(path);
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": config file not found");
  std::stringstream ss;
  ss << in.rdbuf();
  return Config::fromString(applyOverrides(ss.str(), overrides, path), path);
}

}  // namespace natlm::runtime
