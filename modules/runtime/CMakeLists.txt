# modules/runtime: the host that loads module plugins and wires them to topics (natlm run), and the
# project's plugins: synthetic_heading (a stand-in source), echo (the test module), heading,
# ring_recorder (calibration runs), frame_recorder (practice games), team_summary.
if(NOT TARGET natlm_dds)
  message(WARNING "natlm: natlm::runtime needs natlm::dds (Fast DDS): not built")
  return()
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/natlm_plugin.cmake)

natlm_add_module(NAME runtime
  SOURCES src/plugin_library.cpp src/host_config.cpp src/host.cpp
  DEPS natlm::interfaces natlm::core natlm::dds ${CMAKE_DL_LIBS})
target_compile_definitions(natlm_runtime PRIVATE BOOST_DLL_USE_STD_FS NATLM_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
install(FILES cmake/natlm_plugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/natlm)

natlm_add_cli(NAME runtime SOURCES src/run_cli.cpp DEPS natlm::runtime)

natlm_add_plugin(NAME synthetic_heading SOURCES plugins/synthetic_heading_module.cpp)
natlm_add_plugin(NAME echo SOURCES plugins/echo_module.cpp)
if(TARGET natlm_heading AND TARGET natlm_horizon AND TARGET natlm_ring)
  natlm_add_plugin(NAME heading SOURCES plugins/heading_module.cpp DEPS natlm::heading natlm::horizon natlm::ring)
endif()
if(TARGET natlm_ring AND TARGET natlm_horizon AND TARGET natlm_dataset)
  natlm_add_plugin(NAME ring_recorder SOURCES plugins/ring_recorder_module.cpp
                   DEPS natlm::ring natlm::horizon natlm::dataset)
endif()
if(TARGET natlm_dataset)
  natlm_add_plugin(NAME frame_recorder SOURCES plugins/frame_recorder_module.cpp DEPS natlm::dataset)
endif()
natlm_add_plugin(NAME team_summary SOURCES plugins/team_summary_module.cpp DEPS natlm::team)
