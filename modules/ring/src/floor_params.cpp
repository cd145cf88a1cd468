// config/ring.yml, section floor: the parameters of floorDistances.
#include "natlm/ring/floor_params.hpp"
#include "natlm/core/config.hpp"
#include "natlm/ring/floor_distance.hpp"

namespace natlm::ring {

FloorParams loadFloorParams(const Config& ring_cfg) {
  const Config f = ring_cfg.section("floor");
  FloorParams p;
  p.bottom_rows = f.integer("bottom_rows", 1, 100);
  p.carpet_chroma_tol = f.number("carpet_chroma_tol", 0.0, 255.0);
  p.carpet_luma_tol = f.number("carpet_luma_tol", 0.0, 255.0);
  p.carpet_gap_px = f.integer("carpet_gap_px", 0, 100);
  p.floor_chroma_tol = f.number("floor_chroma_tol", 0.0, 255.0);
  p.floor_luma_tol = f.number("floor_luma_tol", 0.0, 255.0);
  p.floor_gap_px = f.integer("floor_gap_px", 0, 100);
  p.floor_probe_px = f.integer("floor_probe_px", 1, 50);
  p.max_distance_m = f.number("max_distance_m", 1e-3, 1000.0);
  f.rejectUnknownKeys();
  return p;
}

}  // namespace natlm::ring
