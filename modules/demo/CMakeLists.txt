# natlm::demo — the simulated match (`natlm demo`): one process per robot, each a host running the
# robot config's plugins (sim_source, heading, mhkf, team_summary) over Fast DDS on loopback, and the
# parent that referees, logs and scores them (docs/demo.md). No module is defined here.
if(NOT TARGET natlm_runtime OR NOT TARGET natlm_sim OR NOT TARGET natlm_mhkf OR NOT TARGET natlm_eval
   OR NOT TARGET natlm_ring OR NOT TARGET natlm_landmarks)
  message(WARNING "natlm: natlm::demo needs runtime, sim, mhkf, eval, ring and landmarks: not built")
  return()
endif()
natlm_add_module(NAME demo
  SOURCES src/demo_params.cpp src/robot_firmware.cpp src/robot_process.cpp
          src/child_process.cpp src/match_runner.cpp src/demo_report.cpp src/demo_plots.cpp
          src/survey_collector.cpp src/survey.cpp src/survey_hearing.cpp src/survey_plot.cpp src/survey_responder.cpp
  DEPS natlm::core natlm::interfaces natlm::sim natlm::mhkf natlm::eval natlm::runtime natlm::dds
       natlm::team natlm::dataset natlm::horizon natlm::ring natlm::landmarks opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs)
natlm_add_cli(NAME demo SOURCES src/demo_cli.cpp DEPS natlm::demo)
# The children load these plugins: build them with the natlm executable.
foreach(p sim_source heading mhkf team_summary landmarks)
  if(TARGET natlm_plugin_${p})
    add_dependencies(natlm_demo natlm_plugin_${p})
  endif()
endforeach()
