# Recording figures (docs/record.md): the MCAP writer's and the recorder's throughput, and what a
# recorder on the topic adds to a publishing module's publish().
if(NOT TARGET natlm_dds)
  return()
endif()
natlm_add_bench(NAME bench_record SOURCES bench_record.cpp DEPS natlm::record natlm::dds)
target_include_directories(bench_record PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds ${PROJECT_SOURCE_DIR}/tests/support)
