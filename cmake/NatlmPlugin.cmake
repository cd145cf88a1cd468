# natlm_add_plugin(NAME <n> SOURCES ... [DEPS ...] [DEFINITIONS ...]): a module as a shared-library
# plugin, libnatlm_plugin_<n>.so in <build>/lib/natlm/plugins, installed to lib/natlm/plugins.
# The sources end with NATLM_REGISTER_MODULE(...) (interfaces/plugin.hpp); this function compiles
# them with NATLM_BUILDING_PLUGIN so the line exports the Boost.DLL entry points.
# The top-level CMakeLists.txt includes this file, so every module folder can build its plugin.
set(NATLM_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/natlm/plugins)  # before the guard: directory-scoped
include_guard(GLOBAL)
function(natlm_add_plugin)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS;DEFINITIONS" ${ARGN})
  set(t natlm_plugin_${A_NAME})
  add_library(${t} MODULE ${A_SOURCES})
  set_target_properties(${t} PROPERTIES OUTPUT_NAME natlm_plugin_${A_NAME}
                                        LIBRARY_OUTPUT_DIRECTORY ${NATLM_PLUGIN_OUTPUT_DIR}
                                        INSTALL_RPATH "$ORIGIN/../..")  # <libdir>/natlm/plugins -> <libdir>
  target_compile_definitions(${t} PRIVATE NATLM_BUILDING_PLUGIN BOOST_DLL_USE_STD_FS ${A_DEFINITIONS})
  target_link_libraries(${t} PRIVATE natlm::interfaces natlm::core ${A_DEPS})
  natlm_target_settings(${t})
  install(TARGETS ${t} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/natlm/plugins)
  set_property(GLOBAL APPEND PROPERTY NATLM_PLUGINS ${t})  # (tests that check every plugin depend on them)
endfunction()
