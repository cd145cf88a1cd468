#include "natlm/horizon/yuv.hpp"

namespace natlm::horizon {

void yuvToBgr(const Yuv& c, float& b, float& g, float& r) {
  const float u = c.u - 128.0f, v = c.v - 128.0f;
  r = c.y + 1.402f * v;
  g = c.y - 0.344136f * u - 0.714136f * v;
  b = c.y + 1.772f * u;
}

}  // namespace natlm::horizon
