natlm_add_test(NAME test_heading SOURCES test_baselines.cpp test_horizon_matcher.cpp test_position_matcher.cpp
               test_correlation_kernel.cpp test_band_row_sums.cpp DEPS natlm::heading natlm::ring natlm::core)
target_include_directories(test_heading PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET natlm_sim)
  natlm_add_test(NAME test_heading_regression SOURCES test_regression.cpp
                 DEPS natlm::heading natlm::horizon natlm::ring natlm::dataset natlm::sim)
  target_include_directories(test_heading_regression PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
# Its own binary: it replaces the global operator new to count allocations.
natlm_add_test(NAME test_heading_no_alloc SOURCES test_no_alloc.cpp DEPS natlm::heading natlm::horizon natlm::ring opencv_core)
target_include_directories(test_heading_no_alloc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The CLI's surroundings reader (ring build --distances): linked from the CLI part's objects.
natlm_add_test(NAME test_heading_surroundings SOURCES test_surroundings.cpp DEPS natlm_heading_cli natlm::dataset natlm::core)
target_include_directories(test_heading_surroundings PRIVATE ${PROJECT_SOURCE_DIR}/modules/heading/src/cli)
# natlm heading temperature, end to end (its NLL is natlm evaluate's).
if(TARGET natlm AND TARGET natlm_sim)
  add_test(NAME cli.heading_temperature
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/temperature_cli_test.sh $<TARGET_FILE:natlm>
                   ${CMAKE_BINARY_DIR}/test-tmp/heading-temperature)
  set_tests_properties(cli.heading_temperature PROPERTIES LABELS "heading;integration" TIMEOUT 300)
  add_test(NAME cli.ring_picture
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/ring_picture_cli_test.sh $<TARGET_FILE:natlm>
                   ${CMAKE_BINARY_DIR}/test-tmp/ring-picture)
  set_tests_properties(cli.ring_picture PROPERTIES LABELS "heading;integration" TIMEOUT 120)
endif()
# The full search against the estimator before the coarse-to-fine search (reference/: that code in its
# own namespace, compiled as the library compiles it).
if(TARGET natlm_sim)
  natlm_add_test(NAME test_heading_full_search
                 SOURCES test_full_search.cpp reference/horizon_matcher.cpp reference/horizon_matcher_correlate.cpp
                         reference/horizon_matcher_horizon.cpp reference/horizon_matcher_sampling.cpp
                 DEPS natlm::heading natlm::horizon natlm::ring natlm::dataset natlm::sim)
  target_include_directories(test_heading_full_search PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set_source_files_properties(reference/horizon_matcher.cpp reference/horizon_matcher_correlate.cpp
                              reference/horizon_matcher_horizon.cpp reference/horizon_matcher_sampling.cpp
                              PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
endif()
