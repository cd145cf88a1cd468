natlm_add_test(NAME test_eval
  SOURCES test_json.cpp test_results_io.cpp test_heading_scoring.cpp test_sequence_scoring.cpp test_plots.cpp
  DEPS natlm::eval opencv_imgcodecs
  LABELS eval)
# The CLI handler, linked from its object library (registration runs at start-up).
natlm_add_test(NAME test_eval_cli
  SOURCES test_evaluate_cli.cpp
  DEPS natlm_eval_cli natlm::eval natlm::ring opencv_imgcodecs
  LABELS eval)
