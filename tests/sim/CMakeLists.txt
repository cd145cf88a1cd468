natlm_add_test(NAME test_sim
  SOURCES geometry_test.cpp render_test.cpp determinism_test.cpp dataset_io_test.cpp match_test.cpp
          detector_test.cpp
  DEPS natlm::sim natlm::dataset
  LABELS sim)
