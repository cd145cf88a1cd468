natlm_add_test(NAME test_eval
  SOURCES test_json.cpp test_results_io.cpp test_heading_scoring.cpp test_sequence_scoring.cpp test_plots.cpp
  DEPS natlm::eval opencv_imgcodecs
  LABELS eval)
