#pragma once
// A module's config file with some of its values replaced: how a host that runs the same modules
// for several robots or runs (natlm demo: the match's seed, the run's ring) changes a value without
// copying the file. The file's own relative paths keep resolving beside it.
#include <string>
#include <utility>
#include <vector>

namespace natlm {
class Config;
}

namespace natlm::runtime {

/// key -> value: `key` is a top-level key or `section.key` (one level), `value` a YAML scalar as it
/// would be written in the file (strings quoted).
using ConfigOverrides = std::vector<std::pair<std::string, std::string>>;

/// The text of `yaml` with each key's value replaced (the rest of its line, a comment included,
/// goes). Throws ConfigError naming `origin` and the key when the key is not written in the text
/// on a line of its own.
std::string applyOverrides(const std::string& yaml, const ConfigOverrides& overrides,
                           const std::string& origin);

/// Config::load(path) with `overrides` applied (none: exactly Config::load).
Config loadWithOverrides(const std::string& path, const ConfigOverrides& overrides);

}  // namespace natlm::runtime
