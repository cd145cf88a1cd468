# natlm::sim — the field-world simulator: world model, camera renderer, ground truth, dataset and
# match-sequence writers (docs/sim.md). Its core knows neither the framework nor DDS.
natlm_add_module(NAME sim
  SOURCES src/scene.cpp src/camera_model.cpp src/ground_truth.cpp src/renderer.cpp src/floor_map.cpp
          src/effects.cpp src/world_io.cpp src/world_random.cpp src/sim_config.cpp src/dataset_writer.cpp
          src/match.cpp src/match_features.cpp src/match_writer.cpp src/detector.cpp
  DEPS natlm::core natlm::interfaces natlm::dataset opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_definitions(natlm_sim PRIVATE NATLM_SIM_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
natlm_add_cli(NAME sim SOURCES src/sim_cli.cpp DEPS natlm::sim)
