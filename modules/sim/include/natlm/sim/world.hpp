#pragma once
// The simulated world: an SPL field inside a room of coloured walls, static objects outside the
// carpet and dynamic occluders (robots, people). Everything stands vertically on the floor or floats
// as a horizontal slab (a "2.5D" world of prisms), which is what the report's horizon methods see:
// colours along the horizon, parallax, occlusion and reordering (source report, section 5).
// Field frame as dataset-format.md: x to the opponent goal, y left, z up, metres; degrees CCW from +x.
#include <cstdint>
#include <string>
#include <vector>

namespace natlm::sim {

/// A colour, channels 0..255. Stored B, G, R like OpenCV; world files write it as [r, g, b].
struct Colour {
  float b = 0.0F, g = 0.0F, r = 0.0F;
  static Colour rgb(double r, double g, double b) {
    return {static_cast<float>(b), static_cast<float>(g), static_cast<float>(r)};
  }
};

/// SPL field markings (rule book 2020+ dimensions by default).
struct FieldSpec {
  double length_m = 9.0, width_m = 6.0;  ///< between the outer edges of the boundary lines' centres
  double border_m = 0.7;                 ///< carpet beyond the boundary lines
  double line_width_m = 0.05;
  double centre_circle_diameter_m = 1.5;
  double penalty_area_length_m = 1.65, penalty_area_width_m = 4.0;
  double goal_area_length_m = 0.6, goal_area_width_m = 2.2;
  double penalty_mark_distance_m = 1.3;  ///< from the goal line: marks at x = +-(length/2 - this)
  double penalty_mark_size_m = 0.1;
  bool goals = true;
  double goal_width_m = 1.6;  ///< between post centres: posts at y = +-0.8
  double goal_height_m = 0.8;
  double goal_post_diameter_m = 0.1;
  double goal_depth_m = 0.5;  ///< the net's back frame behind the goal line
  Colour carpet = Colour::rgb(40, 150, 60), line = Colour::rgb(235, 235, 235),
         goal = Colour::rgb(240, 240, 240);
};

/// The room: four walls parallel to the field axes, floor outside the carpet and a ceiling.
struct RoomSpec {
  double x_min_m = -6.5, x_max_m = 6.5, y_min_m = -5.0, y_max_m = 5.0;  ///< wall planes
  double height_m = 3.0;                                                ///< wall height = ceiling height
  double baseboard_height_m = 0.08;
  Colour wall = Colour::rgb(200, 200, 200), floor = Colour::rgb(120, 120, 120),
         ceiling = Colour::rgb(30, 30, 35), baseboard = Colour::rgb(60, 60, 60);
};

enum class WallSide : std::uint8_t { kNorth, kSouth, kEast, kWest };  ///< +y, -y, +x, -x
const char* wallSideName(WallSide side);

/// A coloured rectangle on a wall: door, window, poster, shelf front, curtain...
/// `from_m`, `to_m` run along the wall: the x coordinate on north/south walls, y on east/west walls.
struct WallSegment {
  std::string name, kind;
  WallSide wall = WallSide::kNorth;
  double from_m = 0.0, to_m = 1.0, bottom_m = 0.0, top_m = 2.0;
  Colour colour;
};

enum class Shape : std::uint8_t { kBox, kCylinder, kDesk, kChair };
const char* shapeName(Shape shape);

/// A static object outside the carpet. Boxes and composites use size_x/size_y (before yaw);
/// cylinders use radius. It spans z in [bottom_m, bottom_m + height_m].
struct StaticObject {
  std::string name;
  Shape shape = Shape::kBox;
  double x_m = 0.0, y_m = 0.0, yaw_deg = 0.0;
  double size_x_m = 0.5, size_y_m = 0.5, radius_m = 0.2;
  double bottom_m = 0.0, height_m = 0.5;
  Colour colour;
};

/// A moving occluder placed per frame: a robot on the field or a person at the edge.
struct Occluder {
  enum class Kind : std::uint8_t { kRobot, kPerson } kind = Kind::kRobot;
  double x_m = 0.0, y_m = 0.0;
  Colour body, accent;  ///< robot: shell and jersey; person: shirt and trousers
};

/// How many occluders a frame gets and where they may stand.
struct DynamicSpec {
  int robots_min = 0, robots_max = 0;  ///< other robots on the field
  int people_min = 0, people_max = 0;  ///< people standing outside the carpet
  double people_band_m = 1.0;          ///< people stand within this distance of the carpet edge
};

struct World {
  std::string name;
  FieldSpec field;
  RoomSpec room;
  std::vector<WallSegment> segments;
  std::vector<StaticObject> objects;
  DynamicSpec dynamic;
};

/// Loads a world file (YAML, keys in docs/sim.md). Throws ConfigError naming file and key.
World loadWorld(const std::string& path);
/// Writes `world` as a world file that loadWorld reads back unchanged (to 4 decimals).
void saveWorld(const World& world, const std::string& path);
/// A named preset: `<config_dir>/sim/worlds/<name>.yml`. Presets: lab (default, cluttered),
/// lab-uncluttered, venue (spectators), blank (nearly blank room). Throws ConfigError for an
/// unknown name, listing the known ones.
World presetWorld(const std::string& name, const std::string& config_dir);
World presetWorld(const std::string& name);  ///< with defaultConfigDir()
/// natlm::defaultConfigDir() (natlm/core/install_dirs.hpp).
std::string defaultConfigDir();

/// Clutter levels of the random world generator.
struct RandomWorldParams {
  int segments_per_wall_min = 3, segments_per_wall_max = 7;
  int objects_min = 6, objects_max = 14;
  int robots_min = 2, robots_max = 5, people_min = 0, people_max = 2;
  double people_band_m = 1.0;
  double wall_distance_min_m = 0.8, wall_distance_max_m = 3.0;  ///< beyond the carpet edge
  /// What real rooms have and a random collection of segments lacks: a wall left bare, and a wall
  /// whose segments are copies of one (a row of identical windows, doors or panels, evenly spaced).
  /// Drawn on a stream of their own, so a world without them is the same as before they existed.
  double blank_wall_probability = 0.0, repeat_wall_probability = 0.0;
};
/// Generator settings of the presets: "lab" (cluttered), "lab-uncluttered", "venue" (far walls,
/// spectators), "blank" (nearly blank walls), "hall" (far walls, some bare, rows of identical windows
/// and panels, a few spectators). Throws ConfigError for another name.
RandomWorldParams randomWorldStyle(const std::string& style);
/// A random room around the field, deterministic for `seed`.
World randomWorld(std::uint64_t seed, const RandomWorldParams& params = {});

/// Places the dynamic occluders of one frame: robots on the field, people in the band outside the
/// carpet, none within `keep_clear_m` of (x_m, y_m) (the camera's own robot).
class Rng;
std::vector<Occluder> placeOccluders(const World& world, Rng& rng, double x_m, double y_m,
                                     double keep_clear_m = 0.4);

}  // namespace natlm::sim
