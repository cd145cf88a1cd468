# Fuzz targets for every decoder and parser natlm has (fuzz_targets.hpp). Always: the replay test,
# which drives the same entry points with the committed seed corpus (corpus/<target>/), mutations
# of it and random inputs. With clang and -DNATLM_FUZZ=ON (preset "fuzz", which instruments all of
# natlm's code): a libFuzzer binary fuzz_<target> per target, and the target fuzz_all.
if(NOT TARGET natlm_dds OR NOT TARGET natlm_eval OR NOT TARGET natlm_record)
  return()
endif()
add_library(natlm_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(natlm_fuzz_targets PUBLIC natlm::dds natlm::dataset natlm::eval natlm::ring natlm::horizon natlm::record)
natlm_target_settings(natlm_fuzz_targets)

natlm_add_test(NAME test_fuzz_replay SOURCES test_fuzz_replay.cpp DEPS natlm_fuzz_targets LABELS fuzz)
target_compile_definitions(test_fuzz_replay PRIVATE NATLM_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")

if(NATLM_FUZZ)
  add_custom_target(fuzz_all)
  foreach(t verifySample teamSummary surveyChunk surveyDigest datasetCsv datasetYml config ringFile resultsLine mcapFile)
    string(REGEX REPLACE "([A-Z])" "_\\1" snake ${t})
    string(TOLOWER ${snake} snake)
    add_executable(fuzz_${snake} libfuzzer_main.cpp)
    target_compile_definitions(fuzz_${snake} PRIVATE NATLM_FUZZ_TARGET=${t})
    target_link_options(fuzz_${snake} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${snake} PRIVATE natlm_fuzz_targets)
    add_dependencies(fuzz_all fuzz_${snake})
  endforeach()
endif()
