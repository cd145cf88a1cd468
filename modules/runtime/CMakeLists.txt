# modules/runtime: the host that loads module plugins and wires them to topics (natlm run), the
# plugin loader, and two plugins for tests and examples: synthetic_heading (a stand-in source) and
# echo (the test module). Every other module's plugin is built in its own module folder.
if(NOT TARGET natlm_dds)
  message(WARNING "natlm: natlm::runtime needs natlm::dds (Fast DDS): not built")
  return()
endif()

natlm_add_module(NAME runtime
  SOURCES src/plugin_library.cpp src/host_config.cpp src/host.cpp src/config_overrides.cpp src/remap_check.cpp
  DEPS natlm::interfaces natlm::core natlm::dds ${CMAKE_DL_LIBS})
target_compile_definitions(natlm_runtime PRIVATE BOOST_DLL_USE_STD_FS NATLM_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
install(FILES ${PROJECT_SOURCE_DIR}/cmake/NatlmPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/natlm)

natlm_add_cli(NAME runtime SOURCES src/run_cli.cpp DEPS natlm::runtime)

natlm_add_plugin(NAME synthetic_heading SOURCES plugins/synthetic_heading_module.cpp)
natlm_add_plugin(NAME echo SOURCES plugins/echo_module.cpp)
