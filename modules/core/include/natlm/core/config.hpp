#pragma once
// Config: a module's parameters from one YAML file (yaml-cpp). Every read names the key; a missing
// key, a wrong type or a value out of range throws ConfigError naming the file, the line and the key
// ("heading.yml:9: key 'default.parts' = 40 is outside [1, 16]").
//
// Unknown keys: every key a loader asks for (read, or tested with has(), present or not) is
// recorded in the document the Config and its sections share. rejectUnknownKeys() then names each
// key of the file that nobody asked for, with its line and the nearest key that was asked for in
// the same map ("heading.yml:3: unknown key 'defualt' (nearest known key: 'default')"): a
// misspelled key fails instead of leaving a built-in value in force. A loader that owns a whole
// file (or section) calls it after its last read; a host calls it on a module's config once the
// module's constructor has read what it needs.
//
// Values: numbers and booleans are plain (unquoted) scalars; a boolean is true/false (any case) or
// 1/0; a string is any scalar, quoted or not (a trailing "# comment" is a comment). Duplicate keys
// in one map are refused at load. A Config and its sections are read on one thread at a time.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "natlm/core/error.hpp"

namespace natlm {

class Config {
 public:
  /// Opens `path`; throws ConfigError if it is missing or not valid YAML (JSON is YAML too), naming
  /// the line of a syntax error.
  static Config load(const std::string& path);
  /// A config over an in-memory YAML string (tests, embedded defaults). `origin` names it in errors.
  static Config fromString(const std::string& yaml, const std::string& origin = "<string>");

  /// Sub-section `key` (a map). Throws if missing or not a map.
  [[nodiscard]] Config section(const std::string& key) const;
  /// The list of maps at `key`, each a Config named `key[i]` in errors. Throws if missing or not a
  /// list of maps (an empty list is fine).
  [[nodiscard]] std::vector<Config> sections(const std::string& key) const;
  /// Whether `key` is present (with any value); records `key` as known either way.
  [[nodiscard]] bool has(const std::string& key) const;
  /// This map's keys in file order (a map whose keys are names, e.g. a world's objects). Lists them
  /// only: each still counts as unknown until it is read.
  [[nodiscard]] std::vector<std::string> keys() const;

  [[nodiscard]] double number(const std::string& key, double min, double max) const;
  [[nodiscard]] int integer(const std::string& key, int min, int max) const;
  [[nodiscard]] bool boolean(const std::string& key) const;
  [[nodiscard]] std::string string(const std::string& key) const;
  [[nodiscard]] std::vector<double> numbers(const std::string& key) const;
  /// A list of strings; a single string is taken as a list of one.
  [[nodiscard]] std::vector<std::string> strings(const std::string& key) const;

  /// Optional variants: the default when the key is absent, checked when present.
  [[nodiscard]] double numberOr(const std::string& key, double fallback, double min, double max) const;
  [[nodiscard]] int integerOr(const std::string& key, int fallback, int min, int max) const;
  [[nodiscard]] bool booleanOr(const std::string& key, bool fallback) const;
  [[nodiscard]] std::string stringOr(const std::string& key, const std::string& fallback) const;
  /// The string at `key` as a file path: as written when absolute, else taken relative to the folder
  /// of this config's file (made absolute, normalised), so a config and the files it names move
  /// together. Throws like string().
  [[nodiscard]] std::string path(const std::string& key) const;

  /// Throws ConfigError listing every key under this map (sections and lists of maps included) that
  /// was never asked for, each with its line and the nearest known key of its map. Returns the
  /// number of keys checked (every key of the subtree, at every depth).
  std::size_t rejectUnknownKeys() const;
  /// The number of keys under this map at every depth (what rejectUnknownKeys checks).
  [[nodiscard]] std::size_t keyCount() const;

  /// "file:line: key 'section.key'" (the line where `key` is written, or just the file when absent):
  /// the start of an error message about `key`.
  [[nodiscard]] std::string where(const std::string& key) const;
  [[nodiscard]] const std::string& origin() const;
  /// This section's path inside its file, "" at the top, "default." for section("default").
  [[nodiscard]] const std::string& prefix() const { return prefix_; }

  struct Document;
  struct Node;

 private:
  Config(std::shared_ptr<Document> doc, std::shared_ptr<const Node> node, std::string prefix);

  std::shared_ptr<Document> doc_;     // the parsed file and the keys asked for, shared by its sections
  std::shared_ptr<const Node> node_;  // this map
  std::string prefix_;
};

}  // namespace natlm
