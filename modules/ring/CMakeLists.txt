natlm_add_module(NAME ring
  SOURCES src/ring_builder.cpp src/ring_io.cpp
  DEPS natlm::interfaces natlm::core opencv_core)
