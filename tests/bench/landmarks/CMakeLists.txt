natlm_add_bench(NAME bench_landmarks SOURCES bench_landmarks.cpp DEPS natlm::landmarks)
