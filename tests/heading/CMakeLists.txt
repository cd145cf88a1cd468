natlm_add_test(NAME test_heading SOURCES test_baselines.cpp test_horizon_matcher.cpp DEPS natlm::heading natlm::ring natlm::core)
target_include_directories(test_heading PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
