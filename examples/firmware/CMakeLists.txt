# A firmware's use of natlm, to copy: a project of its own that finds the installed natlm package,
# runs the per-frame heading calls and the host with the installed plugins (README "How to embed a
# module", docs/embedding.md). Build against an installed natlm:
#   cmake -S examples/firmware -B build-fw -DCMAKE_PREFIX_PATH=/opt/natlm && cmake --build build-fw
cmake_minimum_required(VERSION 3.22)
project(natlm_firmware_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(natlm 0.2 REQUIRED)

add_executable(firmware_example main.cpp)
# Every header main.cpp includes comes from one of these targets (their include folders, their
# dependencies: OpenCV's core, Eigen, Fast DDS), nothing from elsewhere:
#   natlm::horizon  natlm/horizon/horizon_sampler.hpp, params.hpp, frame_from_mat.hpp
#   natlm::heading  natlm/heading/estimator.hpp
#   natlm::ring     natlm/ring/ring.hpp, ring_recorder.hpp
#   natlm::runtime  natlm/runtime/host.hpp (the host and the plugin loader)
#   natlm::sim      natlm/sim/*.hpp (the camera frames: a firmware has its own)
#   natlm::core     natlm/core/config.hpp, install_dirs.hpp (and natlm/interfaces/*)
target_link_libraries(firmware_example PRIVATE natlm::horizon natlm::heading natlm::ring natlm::runtime
                                               natlm::sim natlm::core)
