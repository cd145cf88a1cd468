# Scoring of heading likelihoods and pose sequences, and the `natlm evaluate` subcommand.
natlm_add_module(NAME eval
  SOURCES src/json.cpp src/results_io.cpp src/heading_scoring.cpp src/heading_report.cpp
          src/sequence_scoring.cpp src/sequence_report.cpp src/plots.cpp
  DEPS natlm::core natlm::dataset natlm::ring opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
natlm_add_cli(NAME eval SOURCES src/eval_cli.cpp DEPS natlm::eval)
