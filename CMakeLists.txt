cmake_minimum_required(VERSION 3.22)
project(natlm VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Heading from natural landmarks on the horizon, for RoboCup SPL firmware")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(NATLM_BUILD_TESTS "Build the unit, component and integration tests" ON)
option(NATLM_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(NATLM_WERROR "Treat warnings as errors" OFF)
option(NATLM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NATLM_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(BUILD_SHARED_LIBS "Build natlm's module libraries as shared libraries (default: static)" OFF)

# Release: programs, shared libraries and plugins linked without their symbol tables (no debug
# information is built at all; the dynamic symbols a plugin exports stay).
foreach(kind EXE SHARED MODULE)
  set(CMAKE_${kind}_LINKER_FLAGS_RELEASE "${CMAKE_${kind}_LINKER_FLAGS_RELEASE} -s")
endforeach()

# The fuzz build instruments all of natlm's code for libFuzzer's coverage (not only the fuzz entry
# points), with AddressSanitizer and UndefinedBehaviorSanitizer (float-cast-overflow included), any
# finding fatal. Clang only (preset "fuzz"; tests/fuzz).
if(NATLM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "NATLM_FUZZ needs clang (libFuzzer): use the fuzz preset or -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow
                      -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

include(GNUInstallDirs)
# Installed programs and libraries find natlm's shared libraries in <prefix>/<libdir> wherever the
# prefix is (the plugins, one folder deeper, set theirs in NatlmPlugin.cmake).
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(NatlmHelpers)
include(NatlmPlugin)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options filesystem)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET GLOBAL libsodium)  # the team channel's MAC
find_package(yaml-cpp 0.7 REQUIRED)  # natlm::Config
pkg_check_modules(LIBYAML REQUIRED IMPORTED_TARGET GLOBAL yaml-0.1)  # ring files, dataset.yml (core/yaml_tree.hpp)
find_package(ZLIB REQUIRED)  # gzip'ed ring files (modules/ring)
find_package(nlohmann_json 3.10 REQUIRED)  # JSON (modules/eval, modules/view)
find_package(fastcdr QUIET)
find_package(fastrtps 2.9 QUIET)

add_subdirectory(interfaces)
# Modules in dependency order; each folder holds one module (a pure core + its firmware module).
set(natlm_all_modules clicore core team horizon dataset ring heading eval sim landmarks mhkf dds runtime record view demo cli)
set(NATLM_MODULES all CACHE STRING "Modules to build: all, or a list of them (a subset builds a smaller natlm)")
if(NATLM_MODULES STREQUAL "all")
  set(natlm_modules ${natlm_all_modules})
else()
  set(natlm_modules ${NATLM_MODULES})
  if("dds" IN_LIST natlm_modules AND NOT "team" IN_LIST natlm_modules)
    list(APPEND natlm_modules team)  # the team channel's codecs travel inside natlm::dds
  endif()
endif()
foreach(m ${natlm_all_modules})
  if(m IN_LIST natlm_modules AND EXISTS ${PROJECT_SOURCE_DIR}/modules/${m}/CMakeLists.txt)
    add_subdirectory(modules/${m})
  endif()
endforeach()

if(NATLM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

natlm_install_package()

# The docs' diagrams: docs/figures/*.dot -> .svg (graphviz, scripts/setup.sh --docs). Not part of `all`.
add_custom_target(docs-figures COMMAND ${PROJECT_SOURCE_DIR}/scripts/docs_figures.sh
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "Rendering docs/figures/*.dot" VERBATIM)
