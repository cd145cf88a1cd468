natlm_add_test(NAME test_horizon SOURCES test_horizon_sampler.cpp test_occluder_mask.cpp
  DEPS natlm::horizon opencv_core opencv_imgproc)
