# Shared build settings for every natlm target.
set(NATLM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual)
# GCC 12 at -O3 (Release) reports std::string concatenations as overlapping memcpy (-Wrestrict,
# GCC bug 105329, fixed in 13): a false positive in libstdc++'s inlined code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND NATLM_WARNINGS -Wno-restrict)
endif()

function(natlm_target_settings target)
  target_compile_options(${target} PRIVATE ${NATLM_WARNINGS})
  if(NATLM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(NATLM_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# natlm_add_module(NAME <m> SOURCES ... DEPS ...): library natlm_<m> (alias natlm::<m>) from
# modules/<m>/src with public headers in modules/<m>/include/natlm/<m>/, installed and exported.
function(natlm_add_module)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(t natlm_${A_NAME})
  add_library(${t} ${A_SOURCES})
  add_library(natlm::${A_NAME} ALIAS ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${A_NAME} OUTPUT_NAME natlm_${A_NAME})
  target_include_directories(${t} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${t} PUBLIC ${A_DEPS} PRIVATE ${A_PRIVATE_DEPS})
  natlm_target_settings(${t})
  install(TARGETS ${t} EXPORT natlmTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
    install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endfunction()

# natlm_add_test(NAME <n> SOURCES ... DEPS ... [LABELS ...]): a GoogleTest binary registered with CTest.
function(natlm_add_test)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${A_NAME} ${A_SOURCES})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${A_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${A_NAME} PRIVATE NATLM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               NATLM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  natlm_target_settings(${A_NAME})
  # (PRE_TEST: listed when ctest runs, not right after linking, where a just-written binary can
  # still be "text file busy" for the discovery step and fail the build)
  gtest_discover_tests(${A_NAME} DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${A_LABELS}")
endfunction()

# natlm_add_bench(NAME <n> SOURCES ... DEPS ...): a Google Benchmark binary (not run by CTest).
function(natlm_add_bench)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS" ${ARGN})
  add_executable(${A_NAME} ${A_SOURCES})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} benchmark::benchmark)
  target_compile_definitions(${A_NAME} PRIVATE NATLM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  natlm_target_settings(${A_NAME})
endfunction()

function(natlm_install_package)
  include(CMakePackageConfigHelpers)
  install(EXPORT natlmTargets NAMESPACE natlm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/natlm)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/natlmConfig.cmake.in
      ${PROJECT_BINARY_DIR}/natlmConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/natlm)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/natlmConfigVersion.cmake
      COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/natlmConfig.cmake ${PROJECT_BINARY_DIR}/natlmConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/natlm)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/natlm/config
          COMPONENT natlm_config)
endfunction()

# natlm_add_cli(NAME <m> SOURCES ... DEPS ...): the module's natlm subcommands, as an OBJECT library
# natlm_<m>_cli linked into build/bin/natlm (static registration survives in object files).
function(natlm_add_cli)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS" ${ARGN})
  set(t natlm_${A_NAME}_cli)
  add_library(${t} OBJECT ${A_SOURCES})
  target_link_libraries(${t} PUBLIC ${A_DEPS} natlm_cli_core)
  natlm_target_settings(${t})
  set_property(GLOBAL APPEND PROPERTY NATLM_CLI_PARTS ${t})
endfunction()
