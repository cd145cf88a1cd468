natlm_add_bench(NAME bench_eval SOURCES bench_eval.cpp DEPS natlm::eval)
