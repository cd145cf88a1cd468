# Tests of modules/dds: DdsBus in one process, and two-process exchanges with the natlm_dds_peer helper.
if(TARGET natlm_dds)
  add_executable(natlm_dds_peer dds_peer.cpp)
  target_link_libraries(natlm_dds_peer PRIVATE natlm::dds)
  target_compile_definitions(natlm_dds_peer PRIVATE NATLM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(natlm_dds_peer PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  natlm_target_settings(natlm_dds_peer)

  natlm_add_test(NAME test_dds_bus SOURCES test_dds_bus.cpp test_team_channel_auth.cpp test_camera_frames.cpp test_firmware_inputs.cpp DEPS natlm::dds LABELS dds)
  natlm_add_test(NAME test_dds_processes SOURCES test_dds_processes.cpp DEPS natlm::dds LABELS dds)
  target_compile_definitions(test_dds_processes PRIVATE NATLM_DDS_PEER="$<TARGET_FILE:natlm_dds_peer>")
  add_dependencies(test_dds_processes natlm_dds_peer)
endif()
