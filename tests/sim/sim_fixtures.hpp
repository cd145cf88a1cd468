#pragma once
// Worlds built in code for the simulator tests (tests never read ../shared).
#include <filesystem>
#include <string>

#include "natlm/sim/sim_config.hpp"
#include "natlm/sim/world.hpp"
#include "scratch.hpp"

namespace natlm::sim::test {

/// An empty room: walls at x = +-xw, y = +-yw, no segments, objects, goals or baseboard, no
/// occluders. Wall, floor and carpet colours far apart so that pixels can be classified.
inline World emptyRoom(double xw = 6.5, double yw = 5.0) {
  World w;
  w.name = "empty";
  w.room.x_min_m = -xw, w.room.x_max_m = xw, w.room.y_min_m = -yw, w.room.y_max_m = yw;
  w.room.baseboard_height_m = 0.0;
  w.room.wall = Colour::rgb(200, 40, 40);
  w.room.ceiling = Colour::rgb(0, 0, 0);
  w.room.floor = Colour::rgb(40, 40, 200);
  w.field.carpet = Colour::rgb(40, 200, 40);
  w.field.line = w.field.carpet;  // no visible lines
  w.field.goals = false;
  return w;
}

/// Default simulator parameters at a small image size (fast tests).
inline SimParams smallParams(int width = 160, int height = 120) {
  SimParams p;
  p.camera = CameraModel::fromFov(width, height, 56.3, 0.5);
  return p;
}

/// A fresh scratch folder of the running test (tests/support/scratch.hpp), one per `name`.
inline std::string tempDir(const std::string& name) { return natlm::testsupport::testScratch(name).str(); }

}  // namespace natlm::sim::test
