#include "natlm/demo/demo_params.hpp"

#include <filesystem>

#include "natlm/core/config.hpp"

namespace natlm::demo {
namespace {

std::string besides(const Config& c, const std::string& key) {
  const std::filesystem::path p(c.string(key));
  if (p.is_absolute()) return p.string();
  return std::filesystem::absolute(std::filesystem::path(c.origin()).parent_path() / p).lexically_normal().string();
}

}  // namespace

DemoParams DemoParams::load(const std::string& path) {
  const Config c = Config::load(path);
  DemoParams p;
  const Config perception = c.section("perception");
  p.perception_every_n = perception.integer("every_n_frames", 1, 30);
  p.band_margin_px = perception.integer("band_margin_px", 0, 100);
  p.occluders = perception.boolean("occluders");
  p.ring_distances = c.section("ring").boolean("distances");
  const Config heading = c.section("heading");
  p.heading_method = heading.string("method");
  p.horizon_config = besides(heading, "horizon_config");
  p.heading_config = besides(heading, "heading_config");
  const Config filter = c.section("filter");
  p.filter_config = besides(filter, "config");
  p.pickup_signal = filter.boolean("pickup_signal");
  const Config team = c.section("team");
  p.team_config = besides(team, "config");
  p.team_every_n = team.integer("every_n_frames", 1, 300);
  const Config dds = c.section("dds");
  p.local_profile_file = besides(dds, "local_profile_file");
  p.local_participant = dds.string("local_participant");
  p.team_profile_file = besides(dds, "team_profile_file");
  p.team_participant = dds.string("team_participant");
  p.discovery_timeout_s = dds.number("discovery_timeout_s", 0.1, 60.0);
  p.linger_s = dds.number("linger_s", 0.0, 10.0);
  const Config plots = c.section("plots");
  p.heatmap_robot = plots.integer("heatmap_robot", 1, 7);
  p.field_px_per_m = plots.number("field_px_per_m", 10.0, 400.0);
  return p;
}

std::string defaultDemoConfigPath(const std::string& config_dir) {
  return (std::filesystem::path(config_dir) / "demo" / "demo.yml").string();
}

}  // namespace natlm::demo
