# natlm::mhkf — the multi-hypothesis Kalman filter (the core), its firmware module and `natlm track`.
# The library reads no files; `natlm track` reads the dataset (its command line side).
natlm_add_module(NAME mhkf
  SOURCES src/field_model.cpp src/surround_distance.cpp src/params.cpp src/feature_model.cpp src/mhkf.cpp
          src/mhkf_features.cpp src/mhkf_heading.cpp src/mhkf_seed.cpp src/mhkf_verify.cpp src/mhkf_symmetry.cpp
          src/mhkf_pose.cpp src/pose_output.cpp src/simulated_heading.cpp src/track.cpp
  DEPS natlm::core natlm::interfaces Eigen3::Eigen)
# The firmware module: heading likelihoods, odometry, field features in; pose hypotheses out.
natlm_add_plugin(NAME mhkf SOURCES src/mhkf_module.cpp DEPS natlm::mhkf natlm::ring)

if(TARGET natlm_dataset)
  set(mhkf_cli_sources src/mhkf_cli.cpp src/track_dataset.cpp)
  set(mhkf_cli_deps natlm::mhkf natlm::dataset)
  # Rows with images need the vision chain; without it `natlm track` still runs --simulated-heading.
  if(TARGET natlm_horizon AND TARGET natlm_ring AND TARGET natlm_heading)
    list(APPEND mhkf_cli_sources src/vision_heading.cpp)
    list(APPEND mhkf_cli_deps natlm::horizon natlm::ring natlm::heading)
    set(mhkf_have_vision ON)
  endif()
  # With the scoring module `natlm track` reports kidnaps, flips and their recoveries.
  if(TARGET natlm_eval)
    list(APPEND mhkf_cli_deps natlm::eval)
    set(mhkf_have_eval ON)
  endif()
  natlm_add_cli(NAME mhkf SOURCES ${mhkf_cli_sources} DEPS ${mhkf_cli_deps})
  if(mhkf_have_vision)
    target_compile_definitions(natlm_mhkf_cli PRIVATE NATLM_MHKF_HAVE_VISION=1)
  endif()
  if(mhkf_have_eval)
    target_compile_definitions(natlm_mhkf_cli PRIVATE NATLM_MHKF_HAVE_EVAL=1)
  endif()
endif()
