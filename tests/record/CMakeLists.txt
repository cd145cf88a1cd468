# Tests of modules/record: the MCAP writer and reader, the recorder's queue, natlm record / replay
# over DDS on loopback, and the recorded files read by independent readers (tools/mcap-check, node).
if(NOT TARGET natlm_record)
  return()
endif()
natlm_add_test(NAME test_mcap_io SOURCES test_mcap_io.cpp DEPS natlm::record LABELS record)
if(TARGET natlm_dds)
  find_program(NATLM_NODE node)
  natlm_add_test(NAME test_record_dds SOURCES test_record_dds.cpp DEPS natlm::record natlm::dds LABELS record dds)
  target_include_directories(test_record_dds PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds)
  target_compile_definitions(test_record_dds PRIVATE NATLM_EXE="$<TARGET_FILE:natlm>" NATLM_NODE="${NATLM_NODE}")
  add_dependencies(test_record_dds natlm)
endif()
