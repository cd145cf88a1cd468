#include "eval_scene.hpp"

#include "natlm/landmarks/synthetic_world.hpp"

namespace natlm::landmarks::eval {
namespace {

class FlatScene final : public Scene {
 public:
  FlatScene(std::uint64_t seed, double noise) : world_(randomFlatWorld(seed)), seed_(seed) {
    cam_.noise_sigma = noise;
    cam_.rows = 5;
  }
  [[nodiscard]] std::string name() const override { return "flat:" + std::to_string(seed_); }
  void scan(const Pose2& pose, std::uint64_t noise_seed, std::uint64_t, HorizonScan& out) override {
    std::uint64_t s = noise_seed | 1u;
    renderFlatScan(world_, cam_, pose, s, out);
  }
  [[nodiscard]] double range(double x_m, double y_m, double bearing_deg) const override {
    return world_.cast(x_m, y_m, bearing_deg);
  }

 private:
  FlatWorld world_;
  FlatCamera cam_;
  std::uint64_t seed_;
};

}  // namespace

std::unique_ptr<Scene> makeFlatScene(std::uint64_t seed, double noise_sigma) {
  return std::make_unique<FlatScene>(seed, noise_sigma);
}

}  // namespace natlm::landmarks::eval
