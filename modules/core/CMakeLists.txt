natlm_add_module(NAME core
  SOURCES src/config.cpp src/error.cpp src/nearest.cpp
  DEPS natlm::interfaces opencv_core
  PRIVATE_DEPS yaml-cpp)
