natlm_add_test(NAME test_core SOURCES test_atomic_file.cpp test_config.cpp test_scratch.cpp test_plot.cpp
               test_yaml_tree.cpp
               DEPS natlm::core opencv_imgproc)
