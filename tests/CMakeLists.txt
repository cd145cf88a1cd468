find_package(GTest REQUIRED)
include(GoogleTest)
# One folder per module (unit + component tests), plus integration/ and fuzz/.
# A module's folder only when the module is built (NATLM_MODULES may hold a subset); integration/,
# integration_bands/ and fuzz/ check what they need themselves.
foreach(d core team dataset horizon ring heading eval sim landmarks mhkf dds runtime record view demo cli docs integration integration_bands interop fuzz)
  if(d MATCHES "^(cli|docs|integration|integration_bands|interop|fuzz)$" OR TARGET natlm_${d})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
      add_subdirectory(${d})
    endif()
  endif()
endforeach()
# Benchmarks: tests/bench/<module>/CMakeLists.txt each, built but never run by CTest.
if(NATLM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/bench/*)
  foreach(d ${bench_dirs})
    get_filename_component(_bench_module ${d} NAME)
    if(EXISTS ${d}/CMakeLists.txt AND TARGET natlm_${_bench_module})
      add_subdirectory(${d})
    endif()
  endforeach()
endif()
