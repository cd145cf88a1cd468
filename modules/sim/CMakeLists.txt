# natlm::sim — the field-world simulator: world model, camera renderer, ground truth, dataset and
# match-sequence writers (docs/sim.md). Its core knows neither the framework nor DDS.
natlm_add_module(NAME sim
  SOURCES src/scene.cpp src/camera_model.cpp src/ground_truth.cpp src/renderer.cpp src/floor_map.cpp
          src/effects.cpp src/world_io.cpp src/world_random.cpp src/sim_config.cpp src/dataset_writer.cpp
          src/match.cpp src/match_features.cpp src/match_writer.cpp src/detector.cpp
  DEPS natlm::core natlm::interfaces natlm::dataset opencv_core opencv_imgproc opencv_imgcodecs)
natlm_add_cli(NAME sim SOURCES src/sim_cli.cpp DEPS natlm::sim)
# The simulated robot's senses as a firmware module (camera, odometry, field features, pick-up).
natlm_add_plugin(NAME sim_source SOURCES src/sim_source_module.cpp DEPS natlm::sim natlm::horizon natlm::dataset)
