// DdsBusOptions from a config section (dds_bus.hpp).
#include <filesystem>

#include "natlm/core/config.hpp"
#include "natlm/dds/dds_bus.hpp"

namespace natlm::dds {

DdsBusOptions DdsBusOptions::fromConfig(const Config& c, const std::string& base_dir) {
  DdsBusOptions o;
  for (const auto& f : c.strings("profile_files")) {
    const std::filesystem::path p(f);
    o.profile_files.push_back(
        p.is_absolute() ? p.string() : (std::filesystem::path(base_dir) / p).lexically_normal().string());
  }
  o.participant_profile = c.string("participant_profile");
  o.domain_id = c.integer("domain_id", 0, 232);
  o.team = static_cast<std::uint8_t>(c.integerOr("team", 0, 0, 255));  // a host takes it from `robot:`
  o.default_qos.writer_profile = c.string("writer_profile");
  o.default_qos.reader_profile = c.string("reader_profile");
  o.default_qos.stale_after_ms = c.numberOr("stale_after_ms", 0.0, 0.0, 3.6e6);
  o.verify.known_players = 0;
  for (double p : c.numbers("known_players")) {
    if (p < 0 || p > 31 || p != static_cast<double>(static_cast<int>(p)))
      throw ConfigError(c.where("known_players") + ": entry " + std::to_string(p) + " is not a player 0..31");
    o.verify.known_players |= 1u << static_cast<unsigned>(p);
  }
  o.check_stamp_age = c.boolean("check_stamp_age");
  o.allow_builtin_transports = c.boolean("allow_builtin_transports");
  o.allow_network_profile = c.stringOr("allow_network_profile", "");
  o.drop_rate = c.numberOr("drop_rate", 0.0, 0.0, 1.0);
  o.drop_seed = static_cast<std::uint64_t>(c.integerOr("drop_seed", 1, 0, 1 << 30));
  if (c.has("topics")) {
    // A list of {name, writer_profile, reader_profile, stale_after_ms}: YAML keys here cannot hold '/'.
    for (const Config& t : c.sections("topics"))
      o.topic_qos[t.string("name")] =
          TopicQos{t.string("writer_profile"), t.string("reader_profile"),
                   t.numberOr("stale_after_ms", o.default_qos.stale_after_ms, 0.0, 3.6e6)};
  }
  c.rejectUnknownKeys();
  return o;
}

}  // namespace natlm::dds
