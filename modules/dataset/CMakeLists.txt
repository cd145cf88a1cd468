natlm_add_module(NAME dataset
  SOURCES src/csv.cpp src/dataset.cpp src/dataset_writer.cpp src/occluder_boxes.cpp src/results_writer.cpp
  DEPS natlm::core natlm::interfaces opencv_core opencv_imgcodecs
  PRIVATE_DEPS natlm::horizon)
