natlm_add_module(NAME horizon
  SOURCES src/horizon_sampler.cpp src/band_rows_avx2.cpp src/band_rows_sse2.cpp src/occluder_mask.cpp src/yuv.cpp src/params.cpp
  DEPS natlm::interfaces natlm::core opencv_core)
set_source_files_properties(src/horizon_sampler.cpp src/band_rows_avx2.cpp src/band_rows_sse2.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
