# Integration: the installed package works from another project (find_package(natlm)).
add_test(NAME integration.install_and_find_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(integration.install_and_find_package PROPERTIES LABELS integration TIMEOUT 300)
