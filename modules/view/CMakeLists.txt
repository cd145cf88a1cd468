# modules/view: natlm view, the web page of natlm's topics (Boost.Beast HTTP + WebSocket, JSON with
# nlohmann-json) live from DDS or from a recorded MCAP log. The page (www/) is plain HTML, CSS and
# canvas drawing, installed to share/natlm/view.
if(NOT TARGET natlm_record)
  message(WARNING "natlm: natlm::view needs natlm::record and natlm::dds: not built")
  return()
endif()
find_package(nlohmann_json 3.10 REQUIRED)

natlm_add_module(NAME view
  SOURCES src/view_server.cpp src/view_feed.cpp src/ring_panorama.cpp src/camera_jpeg.cpp
  DEPS natlm::dds natlm::ring Threads::Threads
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs)
natlm_add_cli(NAME view SOURCES src/view_cli.cpp DEPS natlm::view natlm::record nlohmann_json::nlohmann_json)
target_compile_definitions(natlm_view_cli PRIVATE NATLM_VIEW_SOURCE_WWW="${CMAKE_CURRENT_SOURCE_DIR}/www")
install(DIRECTORY www/ DESTINATION ${CMAKE_INSTALL_DATADIR}/natlm/view COMPONENT natlm_view)
