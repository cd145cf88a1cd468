# The natlm command line's conventions, run against the built binary.
if(NOT TARGET natlm_runtime OR NOT TARGET natlm_demo)
  return()
endif()
add_test(NAME cli.conventions COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_conventions_test.sh $<TARGET_FILE:natlm>
                                      ${PROJECT_VERSION})
set_tests_properties(cli.conventions PROPERTIES LABELS "cli;unit" TIMEOUT 60)
