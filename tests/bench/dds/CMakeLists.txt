# DDS figures: natlm_dds_latency (two-process latency, discovery, sizes; docs/topics.md) and a
# Google Benchmark of the conversion / verification / codec costs.
if(NOT TARGET natlm_dds)
  return()
endif()
add_executable(natlm_dds_latency dds_latency.cpp)
target_link_libraries(natlm_dds_latency PRIVATE natlm::dds)
target_compile_definitions(natlm_dds_latency PRIVATE NATLM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
natlm_target_settings(natlm_dds_latency)

natlm_add_bench(NAME bench_dds_team SOURCES bench_team.cpp DEPS natlm::dds)
