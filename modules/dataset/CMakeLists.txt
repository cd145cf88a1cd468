natlm_add_module(NAME dataset
  SOURCES src/csv.cpp src/dataset.cpp src/dataset_writer.cpp src/occluder_boxes.cpp src/results_writer.cpp
  DEPS natlm::core natlm::interfaces opencv_core opencv_imgcodecs
  PRIVATE_DEPS natlm::horizon)
# The practice-game module: camera frames in, a dataset folder out.
natlm_add_plugin(NAME frame_recorder SOURCES src/frame_recorder_module.cpp DEPS natlm::dataset)
