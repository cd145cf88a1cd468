if(NOT TARGET natlm_demo)
  return()
endif()
natlm_add_test(NAME test_demo_units SOURCES demo_units_test.cpp DEPS natlm::demo natlm::eval LABELS demo)
natlm_add_test(NAME test_demo_run SOURCES demo_run_test.cpp DEPS natlm::demo natlm::eval LABELS demo)
# The run test starts build/bin/natlm (the children load the heading and team_summary plugins).
add_dependencies(test_demo_run natlm)
natlm_add_test(NAME test_demo_survey SOURCES survey_test.cpp survey_link_test.cpp DEPS natlm::demo LABELS demo unit)
# The demo in a network namespace with only loopback.
add_test(NAME demo.loopback_only_netns
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/demo_loopback_netns_test.sh $<TARGET_FILE:natlm> ${PROJECT_SOURCE_DIR}/config
                 ${CMAKE_BINARY_DIR}/test-tmp/demo-netns)
set_tests_properties(demo.loopback_only_netns PROPERTIES LABELS "demo;integration" TIMEOUT 300 SKIP_RETURN_CODE 77)
# The survey under 30% loss, without and with the repair: --drop-rate (checked), and an nftables
# rule in a network namespace (figures printed; skipped where no namespace or nft).
add_test(NAME demo.survey_loss
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/demo_survey_loss_test.sh $<TARGET_FILE:natlm> ${PROJECT_SOURCE_DIR}/config
                 ${CMAKE_BINARY_DIR}/test-tmp/demo-survey-loss)
set_tests_properties(demo.survey_loss PROPERTIES LABELS "demo;integration" TIMEOUT 300)
add_test(NAME demo.survey_loss_netns
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/demo_survey_loss_test.sh $<TARGET_FILE:natlm> ${PROJECT_SOURCE_DIR}/config
                 ${CMAKE_BINARY_DIR}/test-tmp/demo-survey-loss-netns netns)
set_tests_properties(demo.survey_loss_netns PROPERTIES LABELS "demo;integration" TIMEOUT 300 SKIP_RETURN_CODE 77)
# A robot process killed mid-match (SIGKILL) and started again rejoins: the team's map, the match
# time, its logs appended (40 s at real time).
add_test(NAME demo.restart_robot
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/demo_restart_test.sh $<TARGET_FILE:natlm> ${PROJECT_SOURCE_DIR}/config
                 ${CMAKE_BINARY_DIR}/test-tmp/demo-restart)
set_tests_properties(demo.restart_robot PROPERTIES LABELS "demo;integration" TIMEOUT 300)
# A failed write of the demo (a pose log, the summary) is an error naming the file.
add_test(NAME demo.write_errors
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/demo_write_error_test.sh $<TARGET_FILE:natlm> ${PROJECT_SOURCE_DIR}/config
                 ${CMAKE_BINARY_DIR}/test-tmp/demo-write-errors)
set_tests_properties(demo.write_errors PROPERTIES LABELS "demo;integration" TIMEOUT 300 SKIP_RETURN_CODE 77)
