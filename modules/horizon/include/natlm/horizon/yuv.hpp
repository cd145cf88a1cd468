#pragma once
// Colour conversion used by the horizon sampler: full-range BT.601 (JPEG) YUV, the space the Nao's
// camera delivers (YUV422) and the report's |dY|+|dU|+|dV| tests are defined in.
namespace natlm::horizon {

struct Yuv {
  float y, u, v;
};

/// BGR (0..255 each) to YUV (0..255, U and V centred on 128).
inline Yuv bgrToYuv(float b, float g, float r) {
  return {0.299f * r + 0.587f * g + 0.114f * b, -0.168736f * r - 0.331264f * g + 0.5f * b + 128.0f,
          0.5f * r - 0.418688f * g - 0.081312f * b + 128.0f};
}

/// YUV back to BGR (unclamped), for pictures and the simulator's YUYV output.
void yuvToBgr(const Yuv& c, float& b, float& g, float& r);

}  // namespace natlm::horizon
