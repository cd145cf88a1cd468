#include "natlm/core/config.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace natlm {

Config::Config(cv::FileStorage fs, cv::FileNode node, std::string origin, std::string prefix)
    : fs_(std::move(fs)), node_(std::move(node)), origin_(std::move(origin)), prefix_(std::move(prefix)) {}

Config Config::load(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ConfigError(path + ": config file not found");
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const std::exception& e) {  // cv::Exception, and std::length_error for some malformed keys
    throw ConfigError(path + ": not a valid YAML/JSON config: " + e.what());
  }
  if (!fs.isOpened()) throw ConfigError(path + ": cannot open config file");
  cv::FileNode root = fs.root();
  if (!root.isMap()) throw ConfigError(path + ": not a valid config: the top level must be a map of keys");
  return Config(std::move(fs), root, path, "");
}

Config Config::fromString(const std::string& yaml, const std::string& origin) {
  cv::FileStorage fs;
  try {
    fs.open(yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const std::exception& e) {
    throw ConfigError(origin + ": not a valid YAML/JSON config: " + e.what());
  }
  if (!fs.isOpened()) throw ConfigError(origin + ": cannot parse config");
  cv::FileNode root = fs.root();
  if (!root.isMap()) throw ConfigError(origin + ": not a valid config: the top level must be a map of keys");
  return Config(std::move(fs), root, origin, "");
}

std::string Config::where(const std::string& key) const { return origin_ + ": key '" + prefix_ + key + "'"; }

bool Config::has(const std::string& key) const { return !node_[key].empty(); }

cv::FileNode Config::require(const std::string& key) const {
  cv::FileNode n = node_[key];
  if (n.empty()) throw ConfigError(where(key) + " is missing");
  return n;
}

Config Config::section(const std::string& key) const {
  cv::FileNode n = require(key);
  if (!n.isMap()) throw ConfigError(where(key) + " must be a map");
  return Config(fs_, n, origin_, prefix_ + key + ".");
}

double Config::number(const std::string& key, double min, double max) const {
  cv::FileNode n = require(key);
  if (!n.isReal() && !n.isInt()) throw ConfigError(where(key) + " must be a number");
  const double v = n.real();
  if (!std::isfinite(v) || v < min || v > max) {
    std::ostringstream s;
    s << where(key) << " = " << v << " is outside [" << min << ", " << max << "]";
    throw ConfigError(s.str());
  }
  return v;
}

int Config::integer(const std::string& key, int min, int max) const {
  cv::FileNode n = require(key);
  if (!n.isInt()) throw ConfigError(where(key) + " must be an integer");
  const int v = static_cast<int>(n);
  if (v < min || v > max) {
    std::ostringstream s;
    s << where(key) << " = " << v << " is outside [" << min << ", " << max << "]";
    throw ConfigError(s.str());
  }
  return v;
}

bool Config::boolean(const std::string& key) const {
  cv::FileNode n = require(key);
  if (n.isInt()) return static_cast<int>(n) != 0;
  if (n.isString()) {
    const std::string s = static_cast<std::string>(n);
    if (s == "true" || s == "on" || s == "yes") return true;
    if (s == "false" || s == "off" || s == "no") return false;
  }
  throw ConfigError(where(key) + " must be true/false (or 1/0)");
}

std::string Config::string(const std::string& key) const {
  cv::FileNode n = require(key);
  if (!n.isString()) throw ConfigError(where(key) + " must be a string");
  return static_cast<std::string>(n);
}

std::vector<double> Config::numbers(const std::string& key) const {
  cv::FileNode n = require(key);
  if (!n.isSeq()) throw ConfigError(where(key) + " must be a list of numbers");
  std::vector<double> out;
  for (const auto& e : n) {
    if (!e.isReal() && !e.isInt()) throw ConfigError(where(key) + " must hold only numbers");
    out.push_back(e.real());
  }
  return out;
}

double Config::numberOr(const std::string& key, double fallback, double min, double max) const {
  return has(key) ? number(key, min, max) : fallback;
}
int Config::integerOr(const std::string& key, int fallback, int min, int max) const {
  return has(key) ? integer(key, min, max) : fallback;
}
std::string Config::stringOr(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

std::string Config::path(const std::string& key) const {
  const std::filesystem::path p(string(key));
  if (p.is_absolute()) return p.string();
  return std::filesystem::absolute(std::filesystem::path(origin_).parent_path() / p)
      .lexically_normal()
      .string();
}

}  // namespace natlm
