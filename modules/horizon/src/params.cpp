#include "natlm/horizon/params.hpp"

namespace natlm::horizon {

SamplerParams loadSamplerParams(const Config& c) {
  SamplerParams p;
  p.band_rows = c.integer("band_rows", 1, 63);
  p.row_spacing_px = c.number("row_spacing_px", 0.1, 20.0);
  p.column_step_px = c.number("column_step_px", 0.25, 8.0);
  p.max_cols = c.integer("max_cols", 16, 8192);
  // Optional (older configs have none): 0 keeps pixel lengths in image pixels.
  p.reference_focal_px = c.numberOr("reference_focal_px", 0.0, 0.0, 1.0e5);
  p.constant_elevation = c.has("constant_elevation") && c.boolean("constant_elevation");
  if (c.has("occluders")) {  // optional section: a config without it masks nothing
    const Config o = c.section("occluders");
    OccluderParams& q = p.occluders;
    q.enabled = o.boolean("enabled");
    q.max_chroma = o.number("max_chroma", 0.0, 255.0);
    q.min_luma = o.number("min_luma", 0.0, 255.0);
    q.chroma_tolerance = o.number("chroma_tolerance", 0.0, 255.0);
    q.luma_tolerance = o.number("luma_tolerance", 0.0, 255.0);
    q.min_depth_px = o.number("min_depth_px", 0.0, 500.0);
    q.max_masked_share = o.number("max_masked_share", 0.0, 1.0);
    q.gap_px = o.number("gap_px", 0.0, 200.0);
    q.margin_px = o.number("margin_px", 0.0, 200.0);
    q.margin_share = o.number("margin_share", 0.0, 2.0);
    q.min_field_share = o.number("min_field_share", 0.0, 1.0);
    q.column_step_px = o.number("column_step_px", 1.0, 32.0);
    q.scan_step_px = o.number("scan_step_px", 0.5, 16.0);
    q.dilate_px = o.integer("dilate_px", 0, 100);
  }
  c.rejectUnknownKeys();
  return p;
}

}  // namespace natlm::horizon
