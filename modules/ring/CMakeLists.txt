natlm_add_module(NAME ring
  SOURCES src/ring_builder.cpp src/ring_io.cpp src/floor_distance.cpp src/floor_params.cpp src/view_alignment.cpp src/view_overlaps.cpp
          src/ring_picture.cpp src/ring_check.cpp src/ring_recorder.cpp
  DEPS natlm::interfaces natlm::core opencv_core
  PRIVATE_DEPS natlm::horizon opencv_imgproc ZLIB::ZLIB)
# The calibration module: camera frames and the pose on the centre spot in, a ring file out.
if(TARGET natlm_dataset)
  natlm_add_plugin(NAME ring_recorder SOURCES src/ring_recorder_module.cpp
                   DEPS natlm::ring natlm::horizon natlm::dataset)
endif()
natlm_add_cli(NAME ring SOURCES src/ring_distances_cli.cpp DEPS natlm::ring natlm::dataset)
