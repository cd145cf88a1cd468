#pragma once
// Scenes for `natlm landmarks eval`: something that renders a horizon scan for a pose and knows
// the truth (where a horizontal ray from a point meets the static world).
#include <cstdint>
#include <memory>
#include <string>

#include "natlm/interfaces/horizon_scan.hpp"
#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks::eval {

class Scene {
 public:
  virtual ~Scene() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// The scan a robot at `pose` sees (level camera at camera height; the source's own noise).
  /// `shared_seed` selects the dynamic occluders: two calls with the same value see the same ones.
  virtual void scan(const Pose2& pose, std::uint64_t noise_seed, std::uint64_t shared_seed, HorizonScan& out) = 0;
  /// Horizontal distance from (x, y) along field bearing `bearing_deg` to the static world (+inf if none).
  [[nodiscard]] virtual double range(double x_m, double y_m, double bearing_deg) const = 0;
  /// Distance from the field centre along `bearing_deg` to the static world, at camera height.
  [[nodiscard]] virtual double rangeFromCentre(double bearing_deg) const { return range(0.0, 0.0, bearing_deg); }
  [[nodiscard]] virtual double fieldHalfLength() const { return 4.5; }
  [[nodiscard]] virtual double fieldHalfWidth() const { return 3.0; }
};

/// The module's own flat world (synthetic_world.hpp), random for `seed`, with pixel noise.
std::unique_ptr<Scene> makeFlatScene(std::uint64_t seed, double noise_sigma);

/// The simulator's renderer (modules/sim): `world` is a preset name, a world file (.yml) or
/// "random:<seed>". Returns null when natlm was built without the sim module.
std::unique_ptr<Scene> makeSimScene(const std::string& world, bool occluders);

}  // namespace natlm::landmarks::eval
