// Config over yaml-cpp (config.hpp). yaml-cpp rather than OpenCV's FileStorage: FileStorage keeps a
// trailing "# comment" as part of an unquoted string ("sse2   # comment") and knows no line numbers.
#include "natlm/core/config.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "natlm/core/nearest.hpp"

namespace natlm {

struct Config::Document {
  std::string origin;
  YAML::Node root;
  std::map<std::string, std::set<std::string>, std::less<>> asked;  // section prefix -> keys asked for
};

struct Config::Node {
  YAML::Node yaml;  // a map
};

namespace {

using YNode = YAML::Node;

// yaml-cpp's tag of a scalar: "?" when plain (unquoted), "!" when quoted.
bool isPlainScalar(const YNode& n) { return n.IsScalar() && n.Tag() != "!"; }

int lineOfKey(const YNode& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->first.Mark().line + 1;
  return 0;
}

bool parseDouble(const std::string& s, double& v) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e && b != e;
}

bool parseInteger(const std::string& s, long long& v) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e && b != e;
}

std::string describe(const YNode& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "'" + n.Scalar() + "'";
}

// Refuses duplicate keys (yaml-cpp keeps both, lookups see the first) and keys that are not scalars.
void checkStructure(const YNode& n, const std::string& origin, const std::string& prefix) {
  if (n.IsMap()) {
    std::map<std::string, int> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const int line = it->first.Mark().line + 1;
      if (!it->first.IsScalar())
        throw ConfigError(origin + ":" + std::to_string(line) + ": a key in '" + prefix + "' is not a name");
      const std::string k = it->first.Scalar();  // (a copy: the iterator's pair is a temporary)
      if (const auto [pos, fresh] = seen.emplace(k, line); !fresh)
        throw ConfigError(origin + ":" + std::to_string(line) + ": key '" + prefix + k +
                          "' appears twice in its map (first at line " + std::to_string(pos->second) + ")");
      checkStructure(it->second, origin, prefix + k + ".");
    }
  } else if (n.IsSequence()) {
    std::size_t i = 0;
    for (const auto& item : n)
      checkStructure(item, origin, prefix.substr(0, prefix.size() - 1) + "[" + std::to_string(i++) + "].");
  }
}

YNode parse(const std::string& text, const std::string& origin) {
  YNode root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(origin + ": not a valid config: the top level must be a map of keys");
  checkStructure(root, origin, "");
  return root;
}

}  // namespace

Config::Config(std::shared_ptr<Document> doc, std::shared_ptr<const Node> node, std::string prefix)
    : doc_(std::move(doc)), node_(std::move(node)), prefix_(std::move(prefix)) {}

Config Config::load(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ConfigError(path + ": config file not found");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open config file");
  std::ostringstream text;
  text << in.rdbuf();
  return fromString(text.str(), path);
}

Config Config::fromString(const std::string& yaml, const std::string& origin) {
  auto doc = std::make_shared<Document>();
  doc->origin = origin;
  doc->root = parse(yaml, origin);
  auto node = std::make_shared<Node>(Node{doc->root});
  return Config(std::move(doc), std::move(node), "");
}

const std::string& Config::origin() const { return doc_->origin; }

std::string Config::where(const std::string& key) const {
  const int line = lineOfKey(node_->yaml, key);
  return doc_->origin + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": key '" + prefix_ + key +
         "'";
}

namespace {
// The value at `key`, recording `key` as asked for; an undefined node when absent.
YNode lookup(Config::Document& doc, const YNode& map, const std::string& prefix, const std::string& key) {
  doc.asked[prefix].insert(key);
  const YNode& m = map;
  return m[key];
}
}  // namespace

bool Config::has(const std::string& key) const {
  return lookup(*doc_, node_->yaml, prefix_, key).IsDefined();
}

std::vector<std::string> Config::keys() const {
  std::vector<std::string> out;
  for (auto it = node_->yaml.begin(); it != node_->yaml.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

namespace {
YNode require(const Config& c, Config::Document& doc, const YNode& map, const std::string& key) {
  YNode n = lookup(doc, map, c.prefix(), key);
  if (!n.IsDefined()) throw ConfigError(c.where(key) + " is missing");
  return n;
}
}  // namespace

Config Config::section(const std::string& key) const {
  const YNode n = require(*this, *doc_, node_->yaml, key);
  if (!n.IsMap()) throw ConfigError(where(key) + " must be a map of keys, not " + describe(n));
  return Config(doc_, std::make_shared<Node>(Node{n}), prefix_ + key + ".");
}

std::vector<Config> Config::sections(const std::string& key) const {
  const YNode n = require(*this, *doc_, node_->yaml, key);
  if (!n.IsSequence()) throw ConfigError(where(key) + " must be a list of maps, not " + describe(n));
  std::vector<Config> out;
  std::size_t i = 0;
  for (const auto& item : n) {
    const std::string name = prefix_ + key + "[" + std::to_string(i++) + "]";
    if (!item.IsMap())
      throw ConfigError(doc_->origin + ":" + std::to_string(item.Mark().line + 1) + ": '" + name +
                        "' must be a map of keys, not " + describe(item));
    out.push_back(Config(doc_, std::make_shared<Node>(Node{item}), name + "."));
  }
  return out;
}

double Config::number(const std::string& key, double min, double max) const {
  const YNode n = require(*this, *doc_, node_->yaml, key);
  double v = 0.0;
  if (!isPlainScalar(n) || !parseDouble(n.Scalar(), v))
    throw ConfigError(where(key) + " must be a number, not " + describe(n));
  if (!std::isfinite(v) || v < min || v > max) {
    std::ostringstream s;
    s << where(key) << " = " << n.Scalar() << " is outside [" << min << ", " << max << "]";
    throw ConfigError(s.str());
  }
  return v;
}

int Config::integer(const std::string& key, int min, int max) const {
  const YNode n = require(*this, *doc_, node_->yaml, key);
  long long v = 0;
  if (!isPlainScalar(n) || !parseInteger(n.Scalar(), v))
    throw ConfigError(where(key) + " must be an integer, not " + describe(n));
  if (v < min || v > max) {
    std::ostringstream s;
    s << where(key) << " = " << v << " is outside [" << min << ", " << max << "]";
    throw ConfigError(s.str());
  }
  return static_cast<int>(v);
}

bool Config::boolean(const std::string& key) const {
  const YNode n = require(*this, *doc_, node_->yaml, key);
  if (isPlainScalar(n)) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "TRUE" || s == "1") return true;
    if (s == "false" || s == "False" || s == "FALSE" || s == "0") return false;
  }
  throw ConfigError(where(key) + " must be true/false (or 1/0), not " + describe(n));
}

std::string Config::string(const std::string& key) const {
  const YNode n = require(*this, *doc_, node_->yaml, key);
  if (!n.IsScalar()) throw ConfigError(where(key) + " must be a string, not " + describe(n));
  return n.Scalar();
}

std::vector<double> Config::numbers(const std::string& key) const {
  const YNode n = require(*this, *doc_, node_->yaml, key);
  if (!n.IsSequence()) throw ConfigError(where(key) + " must be a list of numbers, not " + describe(n));
  std::vector<double> out;
  for (const auto& e : n) {
    double v = 0.0;
    if (!isPlainScalar(e) || !parseDouble(e.Scalar(), v))
      throw ConfigError(where(key) + " must hold only numbers, not " + describe(e));
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Config::strings(const std::string& key) const {
  const YNode n = require(*this, *doc_, node_->yaml, key);
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence()) throw ConfigError(where(key) + " must be a list of strings, not " + describe(n));
  std::vector<std::string> out;
  for (const auto& e : n) {
    if (!e.IsScalar()) throw ConfigError(where(key) + " must hold only strings, not " + describe(e));
    out.push_back(e.Scalar());
  }
  return out;
}

double Config::numberOr(const std::string& key, double fallback, double min, double max) const {
  return has(key) ? number(key, min, max) : fallback;
}
int Config::integerOr(const std::string& key, int fallback, int min, int max) const {
  return has(key) ? integer(key, min, max) : fallback;
}
bool Config::booleanOr(const std::string& key, bool fallback) const {
  return has(key) ? boolean(key) : fallback;
}
std::string Config::stringOr(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

std::string Config::path(const std::string& key) const {
  const std::filesystem::path p(string(key));
  if (p.is_absolute()) return p.string();
  return std::filesystem::absolute(std::filesystem::path(doc_->origin).parent_path() / p)
      .lexically_normal()
      .string();
}

namespace {

std::size_t countKeys(const YNode& n) {
  std::size_t count = 0;
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) count += 1 + countKeys(it->second);
  } else if (n.IsSequence()) {
    for (const auto& item : n) count += countKeys(item);
  }
  return count;
}

void collectUnknown(const Config::Document& doc, const YNode& map, const std::string& prefix,
                    std::vector<std::string>& errors, std::size_t& count) {
  static const std::set<std::string> none;
  const auto asked_it = doc.asked.find(prefix);
  const std::set<std::string>& asked = asked_it == doc.asked.end() ? none : asked_it->second;
  for (auto it = map.begin(); it != map.end(); ++it) {
    ++count;
    // (copies: yaml-cpp's iterator hands out a temporary pair, whose members die with the statement)
    const YNode key = it->first;
    const YNode v = it->second;
    const std::string k = key.Scalar();
    if (asked.count(k) == 0) {
      std::string e =
          doc.origin + ":" + std::to_string(key.Mark().line + 1) + ": unknown key '" + prefix + k + "'";
      if (asked.empty()) {
        e += prefix.empty() ? " (no key of this file is read)"
                            : " (nothing in '" + prefix.substr(0, prefix.size() - 1) + "' is read)";
      } else {
        e += " (nearest known key: '" + prefix +
             nearestWord(k, std::vector<std::string>(asked.begin(), asked.end())) + "')";
      }
      errors.push_back(std::move(e));
      continue;
    }
    if (v.IsMap()) {
      collectUnknown(doc, v, prefix + k + ".", errors, count);
    } else if (v.IsSequence()) {
      std::size_t i = 0;
      for (const auto& item : v) {
        if (item.IsMap())
          collectUnknown(doc, item, prefix + k + "[" + std::to_string(i) + "].", errors, count);
        ++i;
      }
    }
  }
}

}  // namespace

std::size_t Config::keyCount() const { return countKeys(node_->yaml); }

std::size_t Config::rejectUnknownKeys() const {
  std::vector<std::string> errors;
  std::size_t count = 0;
  collectUnknown(*doc_, node_->yaml, prefix_, errors, count);
  if (errors.empty()) return count;
  std::string msg = errors.front();
  for (std::size_t i = 1; i < errors.size(); ++i) msg += "\n" + errors[i];
  throw ConfigError(msg);
}

}  // namespace natlm
