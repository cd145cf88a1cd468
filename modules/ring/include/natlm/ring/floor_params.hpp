#pragma once
// Loading FloorParams from config/ring.yml (section `floor`); a missing key names itself.
#include "natlm/ring/floor_distance.hpp"

namespace natlm {
class Config;
}

namespace natlm::ring {

FloorParams loadFloorParams(const Config& ring_cfg);

}  // namespace natlm::ring
