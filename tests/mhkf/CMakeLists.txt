# Tests of the mhkf module: filter maths, scenarios, robustness, a replayed sequence with a golden output.
add_library(natlm_mhkf_testsim STATIC sim_world.cpp)
target_include_directories(natlm_mhkf_testsim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(natlm_mhkf_testsim PUBLIC natlm::mhkf)
natlm_target_settings(natlm_mhkf_testsim)

natlm_add_test(NAME test_mhkf
  SOURCES test_filter_math.cpp test_scenarios.cpp test_replay.cpp test_module.cpp test_challengers.cpp
          test_ring_distances.cpp test_pose_candidates.cpp
  DEPS natlm::mhkf natlm_mhkf_testsim
  LABELS mhkf)
target_compile_definitions(test_mhkf PRIVATE NATLM_MHKF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Its own binary: it replaces the global operator new to count allocations.
natlm_add_test(NAME test_mhkf_no_alloc SOURCES test_no_alloc.cpp DEPS natlm::mhkf LABELS mhkf)
