natlm_add_test(NAME test_landmarks
  SOURCES test_bands.cpp test_edit_distance.cpp test_triangulation.cpp test_relocalisation.cpp
          test_ring_distance.cpp test_params.cpp test_pipeline.cpp test_landmark_map.cpp
          test_ring_distance_io.cpp
  DEPS natlm::landmarks natlm::dataset
  LABELS unit landmarks)
# The evaluation's relocalisation protocol (head sweep of 1, 3 or 5 frames) on the flat world.
natlm_add_test(NAME test_landmarks_eval
  SOURCES test_eval_views.cpp
  DEPS natlm_landmarks_cli natlm::landmarks
  LABELS unit landmarks)
target_include_directories(test_landmarks_eval PRIVATE ${PROJECT_SOURCE_DIR}/modules/landmarks/src)
# The firmware module, loaded as a plugin.
if(TARGET natlm_runtime AND TARGET natlm_plugin_landmarks)
  natlm_add_test(NAME test_landmarks_module SOURCES test_landmarks_module.cpp DEPS natlm::runtime natlm::landmarks
                 LABELS landmarks)
  target_compile_definitions(test_landmarks_module PRIVATE NATLM_PLUGIN_DIR="${NATLM_PLUGIN_OUTPUT_DIR}")
  add_dependencies(test_landmarks_module natlm_plugin_landmarks)
endif()
