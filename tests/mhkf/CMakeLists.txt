# Tests of the mhkf module: filter maths, scenarios, robustness, a replayed sequence with a golden output.
add_library(natlm_mhkf_testsim STATIC sim_world.cpp)
target_include_directories(natlm_mhkf_testsim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(natlm_mhkf_testsim PUBLIC natlm::mhkf)
natlm_target_settings(natlm_mhkf_testsim)

# The replay reads its sequence back from files the way `natlm track` does (its dataset adapter).
natlm_add_test(NAME test_mhkf
  SOURCES test_filter_math.cpp test_scenarios.cpp test_replay.cpp test_module.cpp test_challengers.cpp
          test_ring_distances.cpp test_pose_candidates.cpp test_symmetry.cpp
          ${PROJECT_SOURCE_DIR}/modules/mhkf/src/track_dataset.cpp
  DEPS natlm::mhkf natlm::dataset natlm_mhkf_testsim
  LABELS mhkf)
target_include_directories(test_mhkf PRIVATE ${PROJECT_SOURCE_DIR}/modules/mhkf/src)
target_compile_definitions(test_mhkf PRIVATE NATLM_MHKF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The firmware module, loaded as a plugin and driven through a bus.
if(TARGET natlm_runtime AND TARGET natlm_plugin_mhkf)
  natlm_add_test(NAME test_mhkf_module SOURCES test_mhkf_module.cpp DEPS natlm::runtime natlm::mhkf LABELS mhkf)
  target_compile_definitions(test_mhkf_module PRIVATE NATLM_PLUGIN_DIR="${NATLM_PLUGIN_OUTPUT_DIR}")
  add_dependencies(test_mhkf_module natlm_plugin_mhkf)
endif()

# Its own binary: it replaces the global operator new to count allocations.
natlm_add_test(NAME test_mhkf_no_alloc SOURCES test_no_alloc.cpp DEPS natlm::mhkf LABELS mhkf)

# natlm track with a ring, end to end (the vision chain reads the config beside mhkf.yml).
if(TARGET natlm AND TARGET natlm_sim AND TARGET natlm_heading)
  add_test(NAME cli.track_with_ring
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/track_with_ring_test.sh $<TARGET_FILE:natlm>
                   ${PROJECT_SOURCE_DIR}/config ${CMAKE_BINARY_DIR}/test-tmp/track-with-ring)
  set_tests_properties(cli.track_with_ring PROPERTIES LABELS "mhkf;integration" TIMEOUT 300)
  add_test(NAME cli.track_head_yaw
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/track_head_yaw_test.sh $<TARGET_FILE:natlm>
                   ${PROJECT_SOURCE_DIR}/config ${CMAKE_BINARY_DIR}/test-tmp/track-head-yaw)
  set_tests_properties(cli.track_head_yaw PROPERTIES LABELS "mhkf;integration" TIMEOUT 300)
endif()
