# Interop: the example publisher and subscriber Debian's fastddsgen generates from natlm's installed
# IDL (a client nobody on this project wrote) against natlm. The programs are generated and built
# by the fixture test (build_stock_programs.sh, about a minute from scratch, seconds when nothing
# changed: its work folder stays in the build tree), then the exchange runs both ways.
if(NOT TARGET natlm_runtime OR NOT TARGET natlm_plugin_team_summary)
  return()
endif()
find_program(NATLM_FASTDDSGEN fastddsgen)
if(NOT NATLM_FASTDDSGEN)
  message(WARNING "natlm: fastddsgen not found: no interop test")
  return()
endif()
set(_work ${CMAKE_CURRENT_BINARY_DIR}/stock)
add_test(NAME interop.build_stock_programs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_stock_programs.sh ${PROJECT_BINARY_DIR} ${_work})
set_tests_properties(interop.build_stock_programs PROPERTIES FIXTURES_SETUP natlm_stock_programs
                     LABELS "interop;integration" TIMEOUT 600 RESOURCE_LOCK natlm_stock_work)

add_executable(test_stock_interop test_stock_interop.cpp)
target_link_libraries(test_stock_interop PRIVATE natlm::dds GTest::gtest GTest::gtest_main)
target_compile_definitions(test_stock_interop PRIVATE NATLM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           NATLM_EXE="$<TARGET_FILE:natlm>" NATLM_STOCK_BIN="${_work}/build")
target_include_directories(test_stock_interop PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
natlm_target_settings(test_stock_interop)
add_dependencies(test_stock_interop natlm natlm_plugin_synthetic_heading natlm_plugin_team_summary)
gtest_discover_tests(test_stock_interop DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS interop FIXTURES_REQUIRED natlm_stock_programs
                                RESOURCE_LOCK natlm_stock_work)
add_test(NAME interop.default_participant_finds_natlm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/default_participant_test.sh $<TARGET_FILE:natlm> ${_work}/build
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(interop.default_participant_finds_natlm PROPERTIES LABELS interop SKIP_RETURN_CODE 77
                     FIXTURES_REQUIRED natlm_stock_programs RESOURCE_LOCK natlm_stock_work TIMEOUT 60)
