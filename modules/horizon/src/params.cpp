#include "natlm/horizon/params.hpp"

namespace natlm::horizon {

SamplerParams loadSamplerParams(const Config& c) {
  SamplerParams p;
  p.band_rows = c.integer("band_rows", 1, 63);
  p.row_spacing_px = c.number("row_spacing_px", 0.1, 20.0);
  p.column_step_px = c.number("column_step_px", 0.25, 8.0);
  p.max_cols = c.integer("max_cols", 16, 8192);
  return p;
}

}  // namespace natlm::horizon
