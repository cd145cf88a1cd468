# The docs' checks: no mentions of rounds of work or issue numbers; scripts/figures.sh writes its sections.
add_test(NAME docs.mentions COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mentions_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME docs.mentions_selftest COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mentions_selftest.sh
                                             ${CMAKE_CURRENT_SOURCE_DIR}/mentions_test.sh
                                             ${CMAKE_CURRENT_BINARY_DIR}/mentions_selftest)
set_tests_properties(docs.mentions docs.mentions_selftest PROPERTIES LABELS "docs" TIMEOUT 30)
add_test(NAME docs.dataflow COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dataflow_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.dataflow PROPERTIES LABELS "docs" TIMEOUT 30)
# scripts/figures.sh's cheapest subset: needs the benchmarks (NATLM_BUILD_BENCH) and the natlm binary.
if(NATLM_BUILD_BENCH AND TARGET natlm_heading AND TARGET natlm_mhkf)
  add_test(NAME docs.figures_script COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/figures_test.sh ${PROJECT_SOURCE_DIR}
                                            ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/figures_script)
  set_tests_properties(docs.figures_script PROPERTIES LABELS "docs" TIMEOUT 180)
endif()
