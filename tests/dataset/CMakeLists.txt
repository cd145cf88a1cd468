natlm_add_test(NAME test_dataset SOURCES test_dataset.cpp test_locate_cli.cpp test_dataset_fuzz.cpp test_occluder_boxes.cpp
  test_dataset_recorder.cpp test_write_faults.cpp test_parsers_refuse.cpp DEPS natlm::dataset natlm::horizon natlm::core opencv_imgcodecs)
add_dependencies(test_dataset natlm)
