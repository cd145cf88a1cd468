#include "natlm/mhkf/field_model.hpp"

#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"

namespace natlm::mhkf {

void FieldLandmarks::add(FeatureKind kind, LandmarkPosition p) {
  int& n = counts_[index(kind)];
  if (n >= kMaxPerKind)
    throw ConfigError("field landmarks: more than 16 of kind " + std::string(featureKindName(kind)));
  positions_[index(kind)][static_cast<std::size_t>(n++)] = p;
}

FieldLandmarks FieldLandmarks::splDefault() {
  FieldLandmarks f;
  // Every position is added with its mirror (-x, -y): the field's point symmetry.
  auto pair = [&f](FeatureKind k, double x, double y) {
    f.add(k, {x, y});
    f.add(k, {-x, -y});
  };
  pair(FeatureKind::kGoalpost, 4.5, 0.8);
  pair(FeatureKind::kGoalpost, 4.5, -0.8);
  f.add(FeatureKind::kCentreCircle, {0.0, 0.0});
  pair(FeatureKind::kPenaltySpot, 3.2, 0.0);
  using Xy = std::initializer_list<std::pair<double, double>>;
  // Field corners, penalty-area corners, goal-area corners (L junctions).
  for (const auto& [x, y] : Xy{{4.5, 3.0}, {4.5, -3.0}, {2.85, 2.0}, {2.85, -2.0}, {3.9, 1.1}, {3.9, -1.1}})
    pair(FeatureKind::kCorner, x, y);
  // Centre line on the touch lines; penalty-area and goal-area lines on the goal lines.
  for (const auto& [x, y] : Xy{{0.0, 3.0}, {4.5, 2.0}, {4.5, -2.0}, {4.5, 1.1}, {4.5, -1.1}})
    pair(FeatureKind::kTJunction, x, y);
  return f;
}

FieldLandmarks FieldLandmarks::fromConfig(const Config& landmarks) {
  FieldLandmarks f;
  for (std::size_t k = 0; k < kFieldFeatureKindNames.size(); ++k) {
    const std::string key(kFieldFeatureKindNames[k]);
    const std::vector<double> xy = landmarks.numbers(key);
    if (xy.size() % 2 != 0)
      throw ConfigError(landmarks.origin() + ": landmarks." + key + " must hold x, y pairs (metres)");
    for (std::size_t i = 0; i + 1 < xy.size(); i += 2) {
      if (std::abs(xy[i]) > 20.0 || std::abs(xy[i + 1]) > 20.0)
        throw ConfigError(landmarks.origin() + ": landmarks." + key + " position out of range [-20, 20] m");
      f.add(static_cast<FeatureKind>(k), {xy[i], xy[i + 1]});
    }
  }
  return f;
}

}  // namespace natlm::mhkf
