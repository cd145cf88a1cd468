# modules/dds: the Fast DDS transport, the only code that includes Fast DDS headers (the team
# channel's codecs, which travel inside it as bytes, are modules/team).

if(NOT fastrtps_FOUND OR NOT fastcdr_FOUND)
  message(WARNING "natlm: Fast DDS (fastrtps 2.9, fastcdr) not found: natlm::dds is not built")
  return()
endif()
find_program(FASTDDSGEN fastddsgen REQUIRED)

# IDL -> C++ at build time into the build tree (never committed, never edited).
set(idl_dir ${PROJECT_SOURCE_DIR}/interfaces/idl)
set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gen_dir ${gen_root}/natlm/dds/idl)
set(gen_srcs)
set(gen_hdrs)
# The representations' IDL (interfaces/idl) and this module's own byte carrier (idl/TeamPayload.idl).
foreach(idl ${idl_dir}/HeadingLikelihood.idl ${idl_dir}/PoseHypotheses.idl ${idl_dir}/TeamSummary.idl
            ${idl_dir}/ColourBands.idl ${idl_dir}/CameraFrame.idl ${idl_dir}/Odometry.idl
            ${idl_dir}/FieldFeatures.idl ${idl_dir}/GameEvent.idl ${CMAKE_CURRENT_SOURCE_DIR}/idl/TeamPayload.idl)
  get_filename_component(n ${idl} NAME_WE)
  set(outs ${gen_dir}/${n}.cxx ${gen_dir}/${n}.h ${gen_dir}/${n}PubSubTypes.cxx ${gen_dir}/${n}PubSubTypes.h)
  add_custom_command(OUTPUT ${outs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
    COMMAND ${FASTDDSGEN} -replace -d ${gen_dir} ${idl}
    DEPENDS ${idl}
    COMMENT "fastddsgen ${n}.idl" VERBATIM)
  list(APPEND gen_srcs ${gen_dir}/${n}.cxx ${gen_dir}/${n}PubSubTypes.cxx)
  list(APPEND gen_hdrs ${gen_dir}/${n}.h ${gen_dir}/${n}PubSubTypes.h)
endforeach()

# Generated code is not ours to warn about: no natlm warning flags, included as a system header.
add_library(natlm_dds_idl STATIC ${gen_srcs} ${gen_hdrs})
add_library(natlm::dds_idl ALIAS natlm_dds_idl)
set_target_properties(natlm_dds_idl PROPERTIES EXPORT_NAME dds_idl)
target_include_directories(natlm_dds_idl SYSTEM PUBLIC $<BUILD_INTERFACE:${gen_root}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(natlm_dds_idl PUBLIC fastcdr fastrtps)
install(TARGETS natlm_dds_idl EXPORT natlmTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${gen_hdrs} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/natlm/dds/idl)
# Every IDL a program needs to speak natlm's topics, beside the representations' (share/natlm/idl).
install(FILES idl/TeamPayload.idl DESTINATION ${CMAKE_INSTALL_DATADIR}/natlm/idl COMPONENT natlm_idl)

natlm_add_module(NAME dds
  SOURCES src/convert.cpp src/dds_channel.cpp src/dds_bus.cpp src/dds_options.cpp src/participant_guard.cpp src/qos_mismatch.cpp
          src/team_payload_link.cpp src/raw_tap.cpp src/raw_decode.cpp
  DEPS natlm::interfaces natlm::core natlm::team natlm_dds_idl
  PRIVATE_DEPS fastrtps)
