# Benchmark of one mhkf filter cycle (12 hypotheses); not run by CTest.
natlm_add_bench(NAME bench_mhkf SOURCES bench_mhkf.cpp DEPS natlm::mhkf)
