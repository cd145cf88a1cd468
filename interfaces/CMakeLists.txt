# natlm::interfaces — the framework-neutral representations and contracts a host sees.
add_library(natlm_interfaces INTERFACE)
add_library(natlm::interfaces ALIAS natlm_interfaces)
set_target_properties(natlm_interfaces PROPERTIES EXPORT_NAME interfaces)
target_include_directories(natlm_interfaces INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(natlm_interfaces INTERFACE cxx_std_20)
install(TARGETS natlm_interfaces EXPORT natlmTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/idl)
  install(DIRECTORY idl/ DESTINATION ${CMAKE_INSTALL_DATADIR}/natlm/idl COMPONENT natlm_idl)
endif()
