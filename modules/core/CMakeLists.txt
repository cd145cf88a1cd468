natlm_add_module(NAME core
  SOURCES src/atomic_file.cpp src/config.cpp src/error.cpp src/input_file.cpp
  DEPS natlm::interfaces opencv_core)
