# The wire contract: DDS types generated from the IDL files at build time
# (never committed) into the library atc_msg. Generated headers land in
# <build>/idl/atc_msg/ and are included as "atc_msg/<name>PubSubTypes.h".
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(ATC_IDL_TYPES aircraft_state radar_sweep speed_advisory sim_clock separation_event aircraft_lifecycle agent_roster
    host_announce launch_request launch_status)
set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/atc_msg)
file(MAKE_DIRECTORY ${_gen_dir})
# fastddsgen's preprocessed copies (<name>.idl.cc) and the JVM's perf data
# would otherwise be left in /tmp by every build.
set(_gen_tmp ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen_tmp)
file(MAKE_DIRECTORY ${_gen_tmp})

set(_gen_sources)
foreach(_type IN LISTS ATC_IDL_TYPES)
  set(_idl ${CMAKE_CURRENT_SOURCE_DIR}/${_type}.idl)
  set(_out ${_gen_dir}/${_type}.h ${_gen_dir}/${_type}.cxx
           ${_gen_dir}/${_type}PubSubTypes.h ${_gen_dir}/${_type}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${_out}
    # -replace: without it stale generated files are silently kept.
    COMMAND ${CMAKE_COMMAND} -E env JAVA_TOOL_OPTIONS=-XX:-UsePerfData
            ${FASTDDSGEN} -replace -cs -t ${_gen_tmp} -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${_gen_dir} ${_idl}
    # aircraft_state.idl and sim_clock.idl are included by radar_sweep.idl
    DEPENDS ${_idl} ${CMAKE_CURRENT_SOURCE_DIR}/aircraft_state.idl ${CMAKE_CURRENT_SOURCE_DIR}/sim_clock.idl
    COMMENT "fastddsgen ${_type}.idl"
    VERBATIM)
  list(APPEND _gen_sources ${_gen_dir}/${_type}.cxx ${_gen_dir}/${_type}PubSubTypes.cxx)
endforeach()

add_library(atc_msg STATIC ${_gen_sources})
target_include_directories(atc_msg SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(atc_msg PUBLIC fastrtps fastcdr)
set_target_properties(atc_msg PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The DDS layer every process shares: participant and topics from the QoS
# profile, typed readers and writers, sample <-> core-type mapping, checks.
add_library(atc_wire STATIC
  wire/agent_minting.cc
  wire/dds_options.cc
  wire/discovery.cc
  wire/mapping.cc
  wire/node.cc
  wire/peer_log.cc
  wire/port_claim.cc
  wire/port_mapping.cc
  wire/qos_profile.cc
  wire/sample_checks.cc
  wire/security.cc
)
find_package(OpenSSL 3 REQUIRED)  # the keystore checks and agent minting (wire/security.cc, wire/agent_minting.cc); Fast DDS's plugins use the same library
target_link_libraries(atc_wire PUBLIC atc_msg atc_airspace CLI11::CLI11 PRIVATE tinyxml2::tinyxml2 OpenSSL::Crypto atc_warnings)
