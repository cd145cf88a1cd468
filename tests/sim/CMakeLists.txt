natlm_add_test(NAME test_sim
  SOURCES geometry_test.cpp render_test.cpp determinism_test.cpp dataset_io_test.cpp match_test.cpp
          detector_test.cpp
  DEPS natlm::sim natlm::dataset
  LABELS sim)
# The simulated robot as a firmware module, loaded as a plugin.
if(TARGET natlm_runtime AND TARGET natlm_plugin_sim_source)
  natlm_add_test(NAME test_sim_source_module SOURCES sim_source_module_test.cpp DEPS natlm::runtime natlm::sim
                 LABELS sim)
  target_compile_definitions(test_sim_source_module PRIVATE NATLM_PLUGIN_DIR="${NATLM_PLUGIN_OUTPUT_DIR}")
  add_dependencies(test_sim_source_module natlm_plugin_sim_source)
endif()
