natlm_add_test(NAME test_ring SOURCES test_ring.cpp test_floor_distance.cpp test_view_alignment.cpp test_ring_picture.cpp
  test_ring_recorder.cpp test_ring_file_refuses.cpp
  DEPS natlm::ring natlm::horizon natlm::core ZLIB::ZLIB)
target_include_directories(test_ring PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../heading)
