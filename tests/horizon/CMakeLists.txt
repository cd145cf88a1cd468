natlm_add_test(NAME test_horizon SOURCES test_horizon_sampler.cpp DEPS natlm::horizon opencv_core)
