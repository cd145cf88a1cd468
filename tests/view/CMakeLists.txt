# Tests of modules/view: the web server's path and size refusals, and the page in Debian's chromium
# (headless, driven by tools/view-check) fed by natlm view from a recorded log.
if(NOT TARGET natlm_view)
  return()
endif()
find_package(nlohmann_json 3.10 REQUIRED)
find_program(NATLM_NODE node)
natlm_add_test(NAME test_view SOURCES test_view.cpp DEPS natlm::view natlm::record natlm::dds natlm::ring nlohmann_json::nlohmann_json opencv_imgcodecs Threads::Threads LABELS view)
target_include_directories(test_view PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds ${PROJECT_SOURCE_DIR}/tests/record)
target_compile_definitions(test_view PRIVATE NATLM_EXE="$<TARGET_FILE:natlm>" NATLM_NODE="${NATLM_NODE}")
add_dependencies(test_view natlm)
