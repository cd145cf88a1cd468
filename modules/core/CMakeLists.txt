natlm_add_module(NAME core
  SOURCES src/atomic_file.cpp src/config.cpp src/error.cpp src/input_file.cpp src/nearest.cpp src/install_dirs.cpp src/plot.cpp
          src/yaml_tree.cpp
  DEPS natlm::interfaces opencv_core
  PRIVATE_DEPS yaml-cpp PkgConfig::LIBYAML opencv_imgproc)
# Where natlm is installed and built (install_dirs.hpp), on that one file: a new prefix rebuilds it alone.
set_source_files_properties(src/install_dirs.cpp PROPERTIES COMPILE_DEFINITIONS
  "NATLM_INSTALL_PREFIX=\"${CMAKE_INSTALL_PREFIX}\";NATLM_INSTALL_DATADIR=\"${CMAKE_INSTALL_DATADIR}\";NATLM_INSTALL_LIBDIR=\"${CMAKE_INSTALL_LIBDIR}\";NATLM_SOURCE_CONFIG_DIR=\"${PROJECT_SOURCE_DIR}/config\";NATLM_BINARY_DIR=\"${PROJECT_BINARY_DIR}\"")
