# Colour bands between two robots over Fast DDS (docs/landmarks-dds.md): the message conversion
# in one process, and two processes (this test and natlm_bands_peer) that exchange bands and build
# the same landmark map.
if(NOT TARGET natlm_landmarks)
  return()
endif()

# bands_message.cpp belongs to natlm_landmarks; until its CMakeLists lists it, compile it here.
get_target_property(_lm_sources natlm_landmarks SOURCES)
list(FILTER _lm_sources INCLUDE REGEX "bands_message\\.cpp$")
set(_bands_msg)
if(NOT _lm_sources)
  set(_bands_msg ${PROJECT_SOURCE_DIR}/modules/landmarks/src/bands_message.cpp)
endif()

natlm_add_test(NAME test_bands_message SOURCES test_bands_message.cpp ${_bands_msg}
               DEPS natlm::landmarks LABELS landmarks integration)

if(TARGET natlm_dds)
  add_executable(natlm_bands_peer bands_peer.cpp ${_bands_msg})
  target_link_libraries(natlm_bands_peer PRIVATE natlm::landmarks natlm::dds)
  target_compile_definitions(natlm_bands_peer PRIVATE NATLM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  natlm_target_settings(natlm_bands_peer)

  natlm_add_test(NAME test_bands_processes SOURCES test_bands_processes.cpp ${_bands_msg}
                 DEPS natlm::landmarks natlm::dds LABELS landmarks dds integration)
  target_compile_definitions(test_bands_processes PRIVATE NATLM_BANDS_PEER="$<TARGET_FILE:natlm_bands_peer>")
  add_dependencies(test_bands_processes natlm_bands_peer)
endif()
