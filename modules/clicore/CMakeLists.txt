# Shared pieces of the natlm CLI: the subcommand registry, option parsing, the progress bar.
add_library(natlm_cli_core STATIC src/registry.cpp src/progress.cpp src/config_dir.cpp)
target_include_directories(natlm_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(natlm_cli_core PUBLIC Boost::program_options natlm::core)
natlm_target_settings(natlm_cli_core)
