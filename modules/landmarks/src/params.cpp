#include "natlm/landmarks/params.hpp"

#include "natlm/core/config.hpp"

namespace natlm::landmarks {

LandmarksParams loadParams(const Config& cfg) {
  LandmarksParams p;
  const Config e = cfg.section("edges");
  p.bands.edge_threshold = e.number("threshold", 1.0, 765.0);
  p.bands.min_band_px = e.integer("min_band_px", 1, 200);
  p.bands.centre_row_only = e.boolean("centre_row_only");
  p.bands.max_bands = e.integer("max_bands", 1, 4096);
  p.bands.normalise_gain = e.boolean("normalise_gain");

  const Config m = cfg.section("matching");
  p.matching.colour_threshold = m.number("colour_threshold", 1.0, 765.0);
  p.matching.colour_cost = m.number("colour_cost", 0.0, 1.0);
  p.matching.max_width_ratio = m.number("max_width_ratio", 0.0, 100.0);
  p.use_gate = m.boolean("use_gate");
  p.use_edges = m.boolean("use_edges");

  const Config t = cfg.section("triangulation");
  p.triangulation.bearing_sigma_deg = t.number("bearing_sigma_deg", 0.001, 30.0);
  p.triangulation.pose_sigma_m = t.number("pose_sigma_m", 0.0, 5.0);
  p.triangulation.min_intersection_angle_deg = t.number("min_intersection_angle_deg", 0.0, 90.0);
  p.triangulation.max_range_m = t.number("max_range_m", 0.1, 100.0);
  p.triangulation.max_sigma_m = t.number("max_sigma_m", 0.001, 100.0);
  p.triangulation.consistent_edges = t.boolean("consistent_edges");

  const Config r = cfg.section("relocalisation");
  p.relocalisation.colour_threshold = r.number("colour_threshold", 1.0, 765.0);
  p.relocalisation.min_angle_deg = r.number("min_angle_deg", 0.0, 90.0);
  p.relocalisation.field_half_length_m = r.number("field_half_length_m", 0.1, 50.0);
  p.relocalisation.field_half_width_m = r.number("field_half_width_m", 0.1, 50.0);
  p.relocalisation.field_margin_m = r.number("field_margin_m", 0.0, 10.0);
  p.relocalisation.cluster_radius_m = r.number("cluster_radius_m", 0.01, 5.0);
  p.relocalisation.cluster_heading_deg = r.number("cluster_heading_deg", 0.1, 180.0);
  p.relocalisation.max_candidates = r.integer("max_candidates", 1, 1000000);
  p.relocalisation.max_clusters = r.integer("max_clusters", 1, 64);
  p.relocalisation.min_cluster_votes = r.integer("min_cluster_votes", 1, 1000);
  p.relocalisation.dominance_ratio = r.number("dominance_ratio", 1.0, 100.0);
  p.relocalisation.verify_deg = r.number("verify_deg", 0.01, 45.0);
  p.relocalisation.refine_gate_deg = r.number("refine_gate_deg", 0.01, 45.0);
  p.relocalisation.refine_iterations = r.integer("refine_iterations", 0, 100);
  p.relocalisation.heading_sigma_deg = r.number("heading_sigma_deg", 0.0, 90.0);
  p.relocalisation.heading_samples = r.integer("heading_samples", 1, 15);
  p.relocalisation.inlier_sigma_deg = r.number("inlier_sigma_deg", 0.01, 30.0);
  p.relocalisation.centre_weight = r.number("centre_weight", 0.0, 1.0);
  p.relocalisation.miss_penalty = r.number("miss_penalty", 0.0, 10.0);
  p.relocalisation.miss_range_m = r.number("miss_range_m", 0.0, 100.0);
  p.relocalisation.min_support = r.integer("min_support", 1, 1000);
  p.relocalisation.min_inliers = r.integer("min_inliers", 1, 1000);

  const Config d = cfg.section("ring_distance");
  p.ring_distance.max_gap_deg = d.number("max_gap_deg", 0.0, 360.0);
  p.ring_distance.min_distance_m = d.number("min_distance_m", 0.0, 100.0);
  p.ring_distance.max_sigma_m = d.number("max_sigma_m", 0.001, 100.0);
  const Config mp = cfg.section("map");
  p.map.fuse_radius_m = mp.number("fuse_radius_m", 0.0, 5.0);
  p.map.colour_threshold = mp.number("colour_threshold", 1.0, 765.0);
  p.map.min_support = mp.integer("min_support", 1, 1000);
  cfg.rejectUnknownKeys();
  return p;
}

LandmarksParams loadParams(const std::string& path) { return loadParams(Config::load(path)); }

}  // namespace natlm::landmarks
