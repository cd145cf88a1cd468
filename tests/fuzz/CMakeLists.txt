# Fuzz targets for receiver-side sample verification and the team summary decoder. With clang and
# -DNATLM_FUZZ=ON: libFuzzer binaries fuzz_verify_sample and fuzz_team_summary. Always: the
# replay test that drives the same entry points with a generated corpus and random inputs.
if(NOT TARGET natlm_dds)
  return()
endif()
add_library(natlm_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(natlm_fuzz_targets PUBLIC natlm::dds)
natlm_target_settings(natlm_fuzz_targets)

natlm_add_test(NAME test_fuzz_replay SOURCES test_fuzz_replay.cpp DEPS natlm_fuzz_targets LABELS fuzz)

if(NATLM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "NATLM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(natlm_fuzz_targets PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(natlm_fuzz_targets INTERFACE -fsanitize=address,undefined)  # the replay test too
  foreach(t verifySample teamSummary)
    string(REGEX REPLACE "([A-Z])" "_\\1" snake ${t})
    string(TOLOWER ${snake} snake)
    add_executable(fuzz_${snake} libfuzzer_main.cpp)
    target_compile_definitions(fuzz_${snake} PRIVATE NATLM_FUZZ_TARGET=${t})
    target_compile_options(fuzz_${snake} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${snake} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${snake} PRIVATE natlm_fuzz_targets)
  endforeach()
endif()
