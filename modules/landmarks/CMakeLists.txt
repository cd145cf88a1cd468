natlm_add_module(NAME landmarks
  SOURCES src/bands.cpp src/edit_distance.cpp src/triangulation.cpp src/relocalisation.cpp
          src/ring_distance.cpp src/landmark_map.cpp src/params.cpp src/synthetic_world.cpp
          src/bands_message.cpp src/pose_verify.cpp src/ring_distance_io.cpp src/survey_map.cpp src/landmark_map_io.cpp
  DEPS natlm::interfaces natlm::core)
# The firmware module: camera frames and the pose in; colour bands and relocalisation candidates out.
natlm_add_plugin(NAME landmarks SOURCES src/landmarks_module.cpp DEPS natlm::landmarks natlm::horizon)

# natlm landmarks eval: on the simulator when it is built, else on the module's own flat world.
set(_lm_cli_sources src/landmarks_cli.cpp src/distances_cli.cpp src/eval_run.cpp src/eval_map.cpp
                     src/eval_scene_flat.cpp)
set(_lm_cli_deps natlm::landmarks)
if(TARGET natlm_sim AND TARGET natlm_horizon)
  list(APPEND _lm_cli_sources src/eval_scene_sim.cpp)
  list(APPEND _lm_cli_deps natlm::sim natlm::horizon)
else()
  list(APPEND _lm_cli_sources src/eval_scene_nosim.cpp)
endif()
natlm_add_cli(NAME landmarks SOURCES ${_lm_cli_sources} DEPS ${_lm_cli_deps})
