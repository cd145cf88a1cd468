# The natlm command-line tool (build/bin/natlm). Each module contributes its subcommands with
# natlm_add_cli (cmake/NatlmHelpers.cmake); this folder, added last, links them all.
add_executable(natlm src/main.cpp)
target_link_libraries(natlm PRIVATE natlm_cli_core)
get_property(parts GLOBAL PROPERTY NATLM_CLI_PARTS)
foreach(m ${parts})
  target_link_libraries(natlm PRIVATE ${m})
endforeach()
natlm_target_settings(natlm)
install(TARGETS natlm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_definitions(natlm PRIVATE NATLM_VERSION="${PROJECT_VERSION}")
