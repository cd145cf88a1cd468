natlm_add_test(NAME test_dataset SOURCES test_dataset.cpp test_locate_cli.cpp test_dataset_fuzz.cpp test_occluder_boxes.cpp DEPS natlm::dataset natlm::core opencv_imgcodecs)
add_dependencies(test_dataset natlm)
