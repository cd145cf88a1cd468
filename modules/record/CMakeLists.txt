# modules/record: natlm's topics into MCAP files and back (natlm record, natlm replay). The MCAP
# writer, reader and the recorder's queue are plain C++; the DDS side is natlm::dds's RawTap.
if(NOT TARGET natlm_dds)
  message(WARNING "natlm: natlm::record needs natlm::dds (Fast DDS): not built")
  return()
endif()

# The IDL text of every natlm type, embedded as the MCAP channels' schemas.
set(NATLM_IDL_ENTRIES "")
foreach(idl ${PROJECT_SOURCE_DIR}/interfaces/idl/HeadingLikelihood.idl ${PROJECT_SOURCE_DIR}/interfaces/idl/PoseHypotheses.idl
            ${PROJECT_SOURCE_DIR}/interfaces/idl/TeamSummary.idl ${PROJECT_SOURCE_DIR}/interfaces/idl/ColourBands.idl
            ${PROJECT_SOURCE_DIR}/interfaces/idl/CameraFrame.idl ${PROJECT_SOURCE_DIR}/interfaces/idl/Odometry.idl
            ${PROJECT_SOURCE_DIR}/interfaces/idl/FieldFeatures.idl ${PROJECT_SOURCE_DIR}/interfaces/idl/GameEvent.idl
            ${PROJECT_SOURCE_DIR}/modules/dds/idl/TeamPayload.idl)
  get_filename_component(n ${idl} NAME_WE)
  file(READ ${idl} text)
  string(APPEND NATLM_IDL_ENTRIES "      {\"natlm::idl::${n}\", R\"natlm_idl(${text})natlm_idl\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${idl})
endforeach()
configure_file(src/idl_texts.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/idl_texts.cpp @ONLY)

natlm_add_module(NAME record
  SOURCES src/mcap_writer.cpp src/mcap_reader.cpp src/topic_catalog.cpp src/recorder.cpp src/replay_plan.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/idl_texts.cpp
  DEPS natlm::core Threads::Threads)
natlm_add_cli(NAME record SOURCES src/record_cli.cpp src/replay_cli.cpp DEPS natlm::record natlm::dds)
