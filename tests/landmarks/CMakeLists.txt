natlm_add_test(NAME test_landmarks
  SOURCES test_bands.cpp test_edit_distance.cpp test_triangulation.cpp test_relocalisation.cpp
          test_ring_distance.cpp test_params.cpp test_pipeline.cpp test_landmark_map.cpp
          test_ring_distance_io.cpp
  DEPS natlm::landmarks natlm::dataset
  LABELS unit landmarks)
