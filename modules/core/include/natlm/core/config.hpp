#pragma once
// Config: a module's parameters from one YAML file (OpenCV FileStorage). Every read names the key;
// a missing key, a wrong type or a value out of range throws ConfigError naming file and key.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "natlm/core/error.hpp"

namespace natlm {

class Config {
 public:
  /// Opens `path`; throws ConfigError if it is missing or not valid YAML/JSON.
  static Config load(const std::string& path);
  /// A config over an in-memory YAML string (tests, embedded defaults). `origin` names it in errors.
  static Config fromString(const std::string& yaml, const std::string& origin = "<string>");

  /// Sub-section `key` (a map). Throws if missing.
  [[nodiscard]] Config section(const std::string& key) const;
  [[nodiscard]] bool has(const std::string& key) const;

  [[nodiscard]] double number(const std::string& key, double min, double max) const;
  [[nodiscard]] int integer(const std::string& key, int min, int max) const;
  [[nodiscard]] bool boolean(const std::string& key) const;
  [[nodiscard]] std::string string(const std::string& key) const;
  [[nodiscard]] std::vector<double> numbers(const std::string& key) const;

  /// Optional variants: the default when the key is absent, range-checked when present.
  [[nodiscard]] double numberOr(const std::string& key, double fallback, double min, double max) const;
  [[nodiscard]] int integerOr(const std::string& key, int fallback, int min, int max) const;
  [[nodiscard]] std::string stringOr(const std::string& key, const std::string& fallback) const;
  /// The string at `key` as a file path: as written when absolute, else taken relative to the folder
  /// of this config's file (made absolute, normalised), so a config and the files it names move
  /// together. Throws like string().
  [[nodiscard]] std::string path(const std::string& key) const;

  [[nodiscard]] const std::string& origin() const { return origin_; }
  [[nodiscard]] const cv::FileNode& node() const { return node_; }

 private:
  Config(cv::FileStorage fs, cv::FileNode node, std::string origin, std::string prefix);
  [[nodiscard]] cv::FileNode require(const std::string& key) const;
  [[nodiscard]] std::string where(const std::string& key) const;

  cv::FileStorage fs_;  // keeps the document alive for node_
  cv::FileNode node_;
  std::string origin_;
  std::string prefix_;
};

}  // namespace natlm
