#pragma once
// What a firmware's motion and vision hand to localisation: odometry, the symmetric field features
// (goal posts, centre circle, penalty spots, corners, T junctions: never WHICH landmark of its kind;
// dataset-format.md, "Sequences"), and the game events a referee or the robot's own sensors raise.
// They travel in-process only (the firmware publishes them on the host's bus).
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace natlm {

/// Odometry since the previous sample, robot frame (x forward, y left).
struct Odometry {
  double dx_m = 0.0, dy_m = 0.0;  ///< metres
  double dtheta_deg = 0.0;        ///< degrees, CCW
  std::int64_t stamp_us = 0;      ///< microseconds (host clock), the end of the interval
  std::uint8_t player = 0;
};

enum class FieldFeatureKind : std::uint8_t { kGoalpost, kCentreCircle, kPenaltySpot, kCorner, kTJunction };
inline constexpr int kFieldFeatureKinds = 5;
/// The kinds' names in the dataset format (observations.csv `kind`), in enum order.
inline constexpr std::array<std::string_view, kFieldFeatureKinds> kFieldFeatureKindNames = {
    "goalpost", "centre_circle", "penalty_spot", "corner", "t_junction"};

inline std::optional<FieldFeatureKind> parseFieldFeatureKind(std::string_view name) {
  for (std::size_t i = 0; i < kFieldFeatureKindNames.size(); ++i)
    if (kFieldFeatureKindNames[i] == name) return static_cast<FieldFeatureKind>(i);
  return std::nullopt;
}
inline std::string_view fieldFeatureKindName(FieldFeatureKind kind) {
  return kFieldFeatureKindNames[static_cast<std::size_t>(kind)];
}

/// One observation of a field feature in the robot frame.
struct FieldFeature {
  FieldFeatureKind kind = FieldFeatureKind::kGoalpost;
  double range_m = 0.0;            ///< distance from the robot, metres
  double bearing_deg = 0.0;        ///< CCW from straight ahead, degrees
  double range_sigma_m = 0.1;      ///< the detector's stated 1-sigma range error, metres
  double bearing_sigma_deg = 2.0;  ///< the detector's stated 1-sigma bearing error, degrees
};

/// The features of one vision cycle (bounded; `n` valid).
struct FieldFeatures {
  static constexpr int kMax = 32;
  std::int64_t stamp_us = 0;  ///< microseconds (host clock)
  std::uint8_t player = 0;
  int n = 0;
  std::array<FieldFeature, kMax> features{};
};

/// Something that happened to the robot: the referee (or the robot's foot sensors) says it was
/// picked up, and will be put down elsewhere.
struct GameEvent {
  enum Kind : std::uint8_t { kPickedUp = 1 };
  std::int64_t stamp_us = 0;  ///< microseconds (host clock)
  std::uint8_t player = 0;
  Kind kind = kPickedUp;
};

}  // namespace natlm
