natlm_add_test(NAME test_core SOURCES test_config.cpp DEPS natlm::core)
