# natlm::mhkf — the multi-hypothesis Kalman filter (core + module class) and `natlm track`.
natlm_add_module(NAME mhkf
  SOURCES src/field_model.cpp src/surround_distance.cpp src/params.cpp src/feature_model.cpp src/mhkf.cpp
          src/mhkf_features.cpp src/mhkf_heading.cpp src/mhkf_seed.cpp src/mhkf_verify.cpp src/mhkf_pose.cpp src/mhkf_module.cpp
          src/simulated_heading.cpp src/track.cpp
  DEPS natlm::core natlm::dataset natlm::interfaces Eigen3::Eigen)

set(mhkf_cli_sources src/mhkf_cli.cpp)
set(mhkf_cli_deps natlm::mhkf)
# Rows with images need the vision chain; without it `natlm track` still runs --simulated-heading.
if(TARGET natlm_horizon AND TARGET natlm_ring AND TARGET natlm_heading)
  list(APPEND mhkf_cli_sources src/vision_heading.cpp)
  list(APPEND mhkf_cli_deps natlm::horizon natlm::ring natlm::heading)
  set(mhkf_have_vision ON)
endif()
natlm_add_cli(NAME mhkf SOURCES ${mhkf_cli_sources} DEPS ${mhkf_cli_deps})
# natlm track's default --config (after $NATLM_CONFIG_DIR): mhkf.yml in natlm::defaultConfigDir(),
# the installed share/natlm/config for an installed natlm (natlm/core/install_dirs.hpp, included
# here for the expression).
target_compile_definitions(natlm_mhkf_cli PRIVATE
  "NATLM_MHKF_DEFAULT_CONFIG=(natlm::defaultConfigDir() + \"/mhkf.yml\")")
target_compile_options(natlm_mhkf_cli PRIVATE
  -include ${PROJECT_SOURCE_DIR}/modules/core/include/natlm/core/install_dirs.hpp)
if(mhkf_have_vision)
  target_compile_definitions(natlm_mhkf_cli PRIVATE NATLM_MHKF_HAVE_VISION=1)
endif()
