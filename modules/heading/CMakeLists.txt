natlm_add_module(NAME heading
  SOURCES src/estimator_factory.cpp src/summarise.cpp src/line_resample.cpp
          src/region_binning.cpp src/cross_correlation.cpp src/horizon_matcher.cpp src/horizon_matcher_sampling.cpp src/horizon_matcher_horizon.cpp
          src/horizon_matcher_correlate.cpp src/horizon_matcher_windows.cpp src/horizon_matcher_coarse.cpp src/band_row_sums.cpp
          src/correlation_kernel.cpp src/correlation_kernel_fixed.cpp
          src/position_matcher.cpp src/scan_check.cpp
  DEPS natlm::interfaces natlm::core natlm::ring opencv_core)
# The firmware module: camera frames in, heading likelihoods out.
natlm_add_plugin(NAME heading SOURCES src/heading_module.cpp DEPS natlm::heading natlm::horizon natlm::ring)
natlm_add_cli(NAME heading
  SOURCES src/cli/pipeline.cpp src/cli/ring_cli.cpp src/cli/surroundings.cpp src/cli/locate_cli.cpp
          src/cli/temperature_cli.cpp
  DEPS natlm::heading natlm::horizon natlm::ring natlm::dataset)
# The estimator's inner loops: -O3 for vectorisation in every build type.
set_source_files_properties(src/horizon_matcher.cpp src/horizon_matcher_sampling.cpp src/horizon_matcher_horizon.cpp src/scan_check.cpp src/band_row_sums.cpp src/horizon_matcher_correlate.cpp src/horizon_matcher_windows.cpp src/horizon_matcher_coarse.cpp src/correlation_kernel.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
# The fixed-point kernels promise the same bits on every instruction set: no multiply-add fused
# behind their back (AVX-512 has FMA, the AVX2 and portable versions do not).
set_source_files_properties(src/correlation_kernel_fixed.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-ffp-contract=off")
