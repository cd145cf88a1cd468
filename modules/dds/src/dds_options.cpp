// DdsBusOptions from a config section (dds_bus.hpp).
#include <filesystem>

#include "natlm/core/config.hpp"
#include "natlm/dds/dds_bus.hpp"

namespace natlm::dds {
namespace {

std::vector<std::string> strings(const Config& c, const std::string& key) {
  const cv::FileNode n = c.node()[key];
  if (n.empty()) throw ConfigError(c.origin() + ": missing key '" + key + "'");
  std::vector<std::string> out;
  if (n.isString()) {
    out.push_back(static_cast<std::string>(n));
    return out;
  }
  if (!n.isSeq()) throw ConfigError(c.origin() + ": key '" + key + "' must be a list of strings");
  for (const auto& item : n) {
    if (!item.isString()) throw ConfigError(c.origin() + ": key '" + key + "' must be a list of strings");
    out.push_back(static_cast<std::string>(item));
  }
  return out;
}

}  // namespace

DdsBusOptions DdsBusOptions::fromConfig(const Config& c, const std::string& base_dir) {
  DdsBusOptions o;
  for (const auto& f : strings(c, "profile_files")) {
    const std::filesystem::path p(f);
    o.profile_files.push_back(p.is_absolute() ? p.string() : (std::filesystem::path(base_dir) / p).lexically_normal().string());
  }
  o.participant_profile = c.string("participant_profile");
  o.domain_id = c.integer("domain_id", 0, 232);
  o.team = static_cast<std::uint8_t>(c.integerOr("team", 0, 0, 255));  // a host takes it from `robot:`
  o.default_qos.writer_profile = c.string("writer_profile");
  o.default_qos.reader_profile = c.string("reader_profile");
  o.verify.known_players = 0;
  for (double p : c.numbers("known_players")) {
    if (p < 0 || p > 31) throw ConfigError(c.origin() + ": known_players entry " + std::to_string(p) + " outside 0..31");
    o.verify.known_players |= 1u << static_cast<unsigned>(p);
  }
  o.check_stamp_age = c.boolean("check_stamp_age");
  o.allow_builtin_transports = c.boolean("allow_builtin_transports");
  if (c.has("topics")) {
    // A list of {name, writer_profile, reader_profile}: YAML keys here cannot hold '/'.
    const cv::FileNode list = c.node()["topics"];
    if (!list.isSeq()) throw ConfigError(c.origin() + ": 'topics' must be a list of {name, writer_profile, reader_profile}");
    int i = 0;
    for (const auto& item : list) {
      const auto field = [&](const char* key) {
        const cv::FileNode v = item[key];
        if (!v.isString())
          throw ConfigError(c.origin() + ": topics[" + std::to_string(i) + "]." + key + " missing or not a string");
        return static_cast<std::string>(v);
      };
      o.topic_qos[field("name")] = TopicQos{field("writer_profile"), field("reader_profile")};
      ++i;
    }
  }
  return o;
}

}  // namespace natlm::dds
