# Tests of modules/runtime: plugin loading (and its errors), the host, and `natlm run` as a process.
if(NOT TARGET natlm_runtime)
  return()
endif()

# Fixtures: the echo module built for a wrong ABI, and a library with no entry point.
set(fixture_dir ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_library(natlm_test_wrong_abi MODULE ${PROJECT_SOURCE_DIR}/modules/runtime/plugins/echo_module.cpp)
target_compile_definitions(natlm_test_wrong_abi PRIVATE NATLM_BUILDING_PLUGIN NATLM_PLUGIN_ABI_OVERRIDE=999)
target_link_libraries(natlm_test_wrong_abi PRIVATE natlm::interfaces natlm::core)
set_target_properties(natlm_test_wrong_abi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${fixture_dir})
natlm_target_settings(natlm_test_wrong_abi)
add_library(natlm_test_not_a_plugin MODULE not_a_plugin.cpp)
set_target_properties(natlm_test_not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${fixture_dir})

natlm_add_test(NAME test_runtime SOURCES test_plugins.cpp test_host.cpp DEPS natlm::runtime LABELS runtime)
target_compile_definitions(test_runtime PRIVATE
  NATLM_PLUGIN_DIR="${NATLM_PLUGIN_OUTPUT_DIR}"
  NATLM_WRONG_ABI_PLUGIN="$<TARGET_FILE:natlm_test_wrong_abi>"
  NATLM_NOT_A_PLUGIN="$<TARGET_FILE:natlm_test_not_a_plugin>"
  NATLM_EXE="$<TARGET_FILE:natlm>")
add_dependencies(test_runtime natlm_test_wrong_abi natlm_test_not_a_plugin natlm_plugin_echo
                 natlm_plugin_synthetic_heading natlm)
if(TARGET natlm_plugin_heading)
  natlm_add_test(NAME test_heading_plugin SOURCES test_heading_plugin.cpp DEPS natlm::runtime natlm::ring LABELS runtime)
  target_compile_definitions(test_heading_plugin PRIVATE NATLM_PLUGIN_DIR="${NATLM_PLUGIN_OUTPUT_DIR}")
  add_dependencies(test_heading_plugin natlm_plugin_heading)
endif()
add_dependencies(test_runtime natlm_plugin_team_summary natlm_plugin_sim_source natlm_plugin_heading natlm_plugin_mhkf)
if(TARGET natlm_plugin_ring_recorder)
  natlm_add_test(NAME test_recorder_plugins SOURCES test_recorder_plugins.cpp
                 DEPS natlm::runtime natlm::ring natlm::dataset LABELS runtime)
  target_compile_definitions(test_recorder_plugins PRIVATE NATLM_PLUGIN_DIR="${NATLM_PLUGIN_OUTPUT_DIR}")
  add_dependencies(test_recorder_plugins natlm_plugin_ring_recorder natlm_plugin_frame_recorder)
endif()
# Every shipped config against the code that reads it (needs every module that reads one).
set(_config_readers natlm_heading natlm_horizon natlm_ring natlm_landmarks natlm_mhkf natlm_sim natlm_team natlm_demo)
set(_all_readers ON)
foreach(t ${_config_readers} natlm_plugin_heading natlm_plugin_ring_recorder natlm_plugin_frame_recorder
          natlm_plugin_team_summary)
  if(NOT TARGET ${t})
    set(_all_readers OFF)
  endif()
endforeach()
if(_all_readers)
  natlm_add_test(NAME test_shipped_configs SOURCES test_shipped_configs.cpp
                 DEPS natlm::runtime natlm::heading natlm::horizon natlm::ring natlm::landmarks natlm::mhkf
                      natlm::sim natlm::team natlm::demo LABELS runtime unit)
  target_compile_definitions(test_shipped_configs PRIVATE NATLM_PLUGIN_DIR="${NATLM_PLUGIN_OUTPUT_DIR}")
  add_dependencies(test_shipped_configs natlm_plugin_echo natlm_plugin_synthetic_heading natlm_plugin_heading
                   natlm_plugin_ring_recorder natlm_plugin_frame_recorder natlm_plugin_team_summary)
endif()

# docs/topics.md against every plugin's declaration.
natlm_add_test(NAME test_topics_doc SOURCES test_topics_doc.cpp DEPS natlm::runtime LABELS runtime)
target_compile_definitions(test_topics_doc PRIVATE NATLM_PLUGIN_DIR="${NATLM_PLUGIN_OUTPUT_DIR}")
get_property(_all_plugins GLOBAL PROPERTY NATLM_PLUGINS)
add_dependencies(test_topics_doc ${_all_plugins})
