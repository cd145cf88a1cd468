natlm_add_bench(NAME bench_heading SOURCES bench_heading.cpp DEPS natlm::heading natlm::ring natlm::horizon natlm::core opencv_core)
target_include_directories(bench_heading PRIVATE ${PROJECT_SOURCE_DIR}/tests/heading)
