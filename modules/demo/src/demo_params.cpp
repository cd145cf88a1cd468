#include "natlm/demo/demo_params.hpp"

#include <filesystem>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"

namespace natlm::demo {
RingSource parseRingSource(const std::string& name, const std::string& where) {
  if (name == "none") return RingSource::kNone;
  if (name == "truth") return RingSource::kTruth;
  if (name == "map") return RingSource::kMap;
  if (name == "floor") return RingSource::kFloor;
  throw ConfigError(where + ": ring.distances must be none, truth, map or floor, not '" + name + "'");
}

const char* ringSourceName(RingSource s) {
  switch (s) {
    case RingSource::kNone:
      return "none";
    case RingSource::kTruth:
      return "truth";
    case RingSource::kMap:
      return "map";
    case RingSource::kFloor:
      return "floor";
  }
  return "?";
}

DemoParams DemoParams::load(const std::string& path) {
  const Config c = Config::load(path);
  DemoParams p;
  p.robot_config = c.path("robot_config");
  p.pickup_signal = c.section("referee").boolean("pickup_signal");
  p.ring_source = parseRingSource(c.section("ring").string("distances"), path);
  const Config survey = c.section("survey");
  SurveyParams& s = p.survey;
  s.enabled = survey.boolean("enabled");
  s.views = survey.integer("views", 1, 32);
  s.sideline = survey.boolean("sideline");
  s.target_range_m = survey.number("target_range_m", 0.5, 50.0);
  s.max_view_offset = survey.integer("max_view_offset", 0, 8);
  s.min_baseline_m = survey.number("min_baseline_m", 0.0, 20.0);
  s.max_baseline_m = survey.number("max_baseline_m", 0.1, 50.0);
  s.pose_sigma_m = survey.number("pose_sigma_m", 0.0, 1.0);
  s.pose_sigma_deg = survey.number("pose_sigma_deg", 0.0, 30.0);
  s.timeout_s = survey.number("timeout_s", 0.1, 60.0);
  s.resend_interval_s = survey.number("resend_interval_s", 0.01, 10.0);
  s.repair = survey.boolean("repair");
  s.max_messages = survey.integer("max_messages", 1, 240);
  s.landmarks_config = survey.path("landmarks_config");
  s.profile_file = survey.path("profile_file");
  s.writer_profile = survey.string("writer_profile");
  s.reader_profile = survey.string("reader_profile");
  if (p.ring_source == RingSource::kMap && !s.enabled)
    throw ConfigError(path +
                      ": ring.distances is map but survey.enabled is 0 (the map comes from the survey)");
  const Config dds = c.section("dds");
  p.discovery_timeout_s = dds.number("discovery_timeout_s", 0.1, 60.0);
  p.linger_s = dds.number("linger_s", 0.0, 10.0);
  const Config plots = c.section("plots");
  p.heatmap_robot = plots.integer("heatmap_robot", 1, 7);
  p.field_px_per_m = plots.number("field_px_per_m", 10.0, 400.0);
  c.rejectUnknownKeys();
  return p;
}

std::string defaultDemoConfigPath(const std::string& config_dir) {
  return (std::filesystem::path(config_dir) / "demo" / "demo.yml").string();
}

}  // namespace natlm::demo
