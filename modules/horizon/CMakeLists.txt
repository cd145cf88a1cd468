natlm_add_module(NAME horizon
  SOURCES src/horizon_sampler.cpp src/occluder_mask.cpp src/yuv.cpp src/params.cpp
  DEPS natlm::interfaces natlm::core opencv_core)
