natlm_add_module(NAME landmarks
  SOURCES src/bands.cpp src/edit_distance.cpp src/triangulation.cpp src/relocalisation.cpp
          src/ring_distance.cpp src/params.cpp src/synthetic_world.cpp
  DEPS natlm::interfaces natlm::core)
