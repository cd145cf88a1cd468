// Built when the sim module is absent: the evaluation falls back to the flat world.
#include "eval_scene.hpp"

namespace natlm::landmarks::eval {

std::unique_ptr<Scene> makeSimScene(const std::string&, bool) { return nullptr; }

}  // namespace natlm::landmarks::eval
