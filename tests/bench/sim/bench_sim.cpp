// Simulator speed: a full frame (320x240 and 640x480) with all effects, a horizon band, and the
// centre-heading truth. The issue asks for a 320x240 frame well under 50 ms on one core.
#include <benchmark/benchmark.h>

#include "natlm/sim/ground_truth.hpp"
#include "natlm/sim/renderer.hpp"
#include "natlm/sim/sim_config.hpp"

namespace natlm::sim {
namespace {

struct Setup {
  World world = randomWorld(1);  // the generator behind the "lab" preset
  SimParams params;
  explicit Setup(int w, int h) { params.camera = CameraModel::fromFov(w, h, 56.3, 0.5); }
};

void renderFull(benchmark::State& state, int w, int h) {
  Setup s(w, h);
  Renderer r(s.world, s.params.camera);
  Rng rng(1);
  for (auto _ : state) {
    const RobotPose pose = drawPose(s.params, s.world.field, rng);
    r.setOccluders(placeOccluders(s.world, rng, pose.x_m, pose.y_m));
    Effects fx = drawEffects(s.params.effects, rng);
    fx.blur_px = 8;  // always the most expensive path
    benchmark::DoNotOptimize(r.render(pose, fx, rng).data);
  }
}

void BM_RenderFrame320x240(benchmark::State& state) { renderFull(state, 320, 240); }
void BM_RenderFrame640x480(benchmark::State& state) { renderFull(state, 640, 480); }

void BM_RenderBand320x240(benchmark::State& state) {
  // 21 rows around the horizon: what the live demo renders per robot and frame.
  Setup s(320, 240);
  Renderer r(s.world, s.params.camera);
  Rng rng(2);
  for (auto _ : state) {
    const RobotPose pose = drawPose(s.params, s.world.field, rng);
    const HorizonLine h = trueHorizon(s.params.camera, pose);
    const int mid = static_cast<int>((h.v0 + h.v1) / 2);
    benchmark::DoNotOptimize(r.renderRows(pose, mid - 10, mid + 10, drawEffects(s.params.effects, rng), rng).data);
  }
}

void BM_CentreHeading(benchmark::State& state) {
  Setup s(320, 240);
  const StaticWorld truth(s.world);
  Rng rng(3);
  for (auto _ : state) benchmark::DoNotOptimize(truth.centreHeading(drawPose(s.params, s.world.field, rng)));
}

BENCHMARK(BM_RenderFrame320x240)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderFrame640x480)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderBand320x240)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CentreHeading)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace natlm::sim

BENCHMARK_MAIN();
