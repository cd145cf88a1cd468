#pragma once
// The symmetric field features the framework's vision reports (dataset-format.md, "Sequences") and
// the known positions of each kind on the field. A feature never says WHICH landmark of its kind it
// is: that ambiguity is what the multi-hypothesis filter resolves.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "natlm/interfaces/motion_and_features.hpp"

namespace natlm {
class Config;
}

namespace natlm::mhkf {

using FeatureKind = FieldFeatureKind;  // (the representation, interfaces/motion_and_features.hpp)
inline constexpr int kFeatureKinds = kFieldFeatureKinds;

/// "goalpost", "centre_circle", "penalty_spot", "corner", "t_junction" (observations.csv); else nullopt.
inline std::optional<FeatureKind> parseFeatureKind(std::string_view name) {
  return parseFieldFeatureKind(name);
}
inline std::string_view featureKindName(FeatureKind kind) { return fieldFeatureKindName(kind); }

using natlm::FieldFeature;  // one observation in the robot frame

struct LandmarkPosition {
  double x_m = 0.0, y_m = 0.0;
};

/// Known landmark positions per kind, field frame (origin at the centre, x to the opponent goal).
/// The set is symmetric under (x, y) -> (-x, -y): every feature fits a pose and its mirrored twin.
class FieldLandmarks {
 public:
  static constexpr int kMaxPerKind = 16;

  /// The SPL field of the brief: 9 x 6 m, goal posts at x = +-4.5, y = +-0.8, penalty spots at
  /// x = +-3.2, centre circle at the origin, corners (field, penalty area, goal area) and T junctions.
  static FieldLandmarks splDefault();
  /// From config section `landmarks`: one list [x0, y0, x1, y1, ...] (metres) per kind name.
  static FieldLandmarks fromConfig(const Config& landmarks);

  void add(FeatureKind kind, LandmarkPosition p);
  [[nodiscard]] int count(FeatureKind kind) const { return counts_[index(kind)]; }
  [[nodiscard]] const LandmarkPosition& at(FeatureKind kind, int i) const {
    return positions_[index(kind)][static_cast<std::size_t>(i)];
  }

 private:
  static std::size_t index(FeatureKind k) { return static_cast<std::size_t>(k); }
  std::array<std::array<LandmarkPosition, kMaxPerKind>, kFeatureKinds> positions_{};
  std::array<int, kFeatureKinds> counts_{};
};

}  // namespace natlm::mhkf
