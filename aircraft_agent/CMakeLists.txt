# The aircraft_agent process: one aircraft's decisions from what it receives over DDS.
# The spawner's message format, also used by the processes that start spawners (supervisor/process/spawner_client.h).
add_library(atc_spawn_protocol STATIC spawn_protocol.cc)
target_link_libraries(atc_spawn_protocol PUBLIC atc_root_include PRIVATE atc_warnings)

add_library(atc_agent STATIC agent_process.cc agent_command_line.cc state_inbox.cc spawner.cc process_title.cc)
target_link_libraries(atc_agent PUBLIC atc_wire atc_cli atc_policy_cli PRIVATE atc_spawn_protocol atc_warnings)

add_executable(aircraft_agent main.cc)
target_link_libraries(aircraft_agent PRIVATE atc_agent atc_warnings)
