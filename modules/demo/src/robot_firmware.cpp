// One demo robot's robot config (robot_firmware.hpp).
#include "natlm/demo/robot_firmware.hpp"

#include "natlm/core/error.hpp"

namespace natlm::demo {
namespace {

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

}  // namespace

runtime::ModuleSpec& moduleOf(runtime::HostConfig& config, std::string_view plugin,
                              const std::string& origin) {
  for (auto& m : config.modules)
    if (m.plugin == plugin) return m;
  throw ConfigError(origin + ": the demo needs a module of plugin '" + std::string(plugin) + "'");
}

runtime::HostConfig robotHostConfig(const DemoParams& p, const RobotRunValues& v) {
  runtime::HostConfig c = runtime::HostConfig::load(p.robot_config);
  if (!c.dds || !c.team_dds)
    throw ConfigError(p.robot_config + ": the demo needs the dds and team_dds sections");
  c.robot.player = static_cast<std::uint8_t>(v.robot);
  c.dds->domain_id = v.domain_base + v.robot;
  c.team_dds->domain_id = v.domain_base;
  c.dds->team = c.team_dds->team = c.robot.team;
  if (v.team_drop_rate >= 0.0) c.team_dds->drop_rate = v.team_drop_rate;
  if (v.camera_on_dds)
    c.dds->topic_qos["natlm/camera"] = dds::TopicQos{"natlm_frame_writer", "natlm_frame_reader", 0.0};
  // The firmware's other inputs on the robot's own domain (small: a recorder keeps what the robot saw).
  for (const char* t : {"natlm/odometry", "natlm/features", "natlm/game_event"})
    c.dds->topic_qos[t] = c.dds->default_qos;
  c.team_dds->drop_seed = v.seed * 1009ULL + static_cast<std::uint64_t>(v.robot);
  moduleOf(c, "sim_source", p.robot_config).overrides = {
      {"world", quoted(v.world_file)},       {"sim_config", quoted(v.sim_params)},
      {"robots", std::to_string(v.robots)},  {"seconds", std::to_string(v.seconds)},
      {"seed", std::to_string(v.seed)},      {"pickup_signal", v.pickup_signal ? "1" : "0"},
      {"start_s", std::to_string(v.start_s)}};
  moduleOf(c, "heading", p.robot_config).overrides = {{"ring", quoted(v.ring)}};
  moduleOf(c, "mhkf", p.robot_config).overrides = {{"ring", quoted(v.filter_ring)},
                                                   {"use_heading", v.use_heading ? "1" : "0"}};
  for (auto& m : c.modules)
    if (m.plugin == "landmarks") m.overrides = {{"map", quoted(v.landmark_map)}};
  if (v.team_messages_per_game > 0)
    moduleOf(c, "team_summary", p.robot_config).overrides = {
        {"budget.team_messages_per_game", std::to_string(v.team_messages_per_game)}};
  return c;
}

}  // namespace natlm::demo
