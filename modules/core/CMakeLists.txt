natlm_add_module(NAME core
  SOURCES src/config.cpp src/error.cpp
  DEPS natlm::interfaces opencv_core)
