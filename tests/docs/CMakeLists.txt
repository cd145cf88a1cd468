# The docs' checks: no mentions of rounds of work or issue numbers; scripts/figures.sh writes its sections.
add_test(NAME docs.mentions COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mentions_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME docs.mentions_selftest COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mentions_selftest.sh
                                             ${CMAKE_CURRENT_SOURCE_DIR}/mentions_test.sh
                                             ${CMAKE_CURRENT_BINARY_DIR}/mentions_selftest)
set_tests_properties(docs.mentions docs.mentions_selftest PROPERTIES LABELS "docs" TIMEOUT 30)
