# A firmware-like project that consumes an installed natlm through find_package (tests/integration).
cmake_minimum_required(VERSION 3.22)
project(natlm_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(natlm 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE natlm::heading natlm::horizon natlm::ring natlm::dataset natlm::runtime
                                       natlm::core)
target_compile_definitions(consumer PRIVATE NATLM_CONFIG_DIR="${natlm_CONFIG_DIR}")
# The firmware's cycle through the host and the installed plugins.
add_executable(consumer_pipeline pipeline.cpp)
target_link_libraries(consumer_pipeline PRIVATE natlm::runtime natlm::ring)
target_compile_definitions(consumer_pipeline PRIVATE NATLM_CONFIG_DIR="${natlm_CONFIG_DIR}"
                                                     NATLM_PLUGIN_DIR="${natlm_PLUGIN_DIR}")
