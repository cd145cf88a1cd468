if(NOT TARGET natlm_demo)
  return()
endif()
natlm_add_test(NAME test_demo_units SOURCES demo_units_test.cpp DEPS natlm::demo natlm::eval LABELS demo)
natlm_add_test(NAME test_demo_run SOURCES demo_run_test.cpp DEPS natlm::demo natlm::eval LABELS demo)
# The run test starts build/bin/natlm (the children load the heading and team_summary plugins).
add_dependencies(test_demo_run natlm)
natlm_add_test(NAME test_demo_survey SOURCES survey_test.cpp survey_link_test.cpp DEPS natlm::demo LABELS demo unit)
