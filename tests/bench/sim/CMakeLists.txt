natlm_add_bench(NAME bench_sim SOURCES bench_sim.cpp DEPS natlm::sim)
