# Integration: the installed package works from another project (find_package(natlm)).
# A sanitized natlm is consumed by a sanitized consumer (the static libraries need the runtimes).
# It checks the installed plugins too, so a build without the runtime module (NATLM_MODULES a subset)
# has no such test.
if(NOT TARGET natlm_runtime)
  return()
endif()
set(_consumer_flags "")
if(NATLM_SANITIZE)
  set(_consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME integration.install_and_find_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 "${_consumer_flags}")
set_tests_properties(integration.install_and_find_package PROPERTIES LABELS integration TIMEOUT 300)
