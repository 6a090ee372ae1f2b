# The aircraft_agent process: one aircraft's decisions from what it receives over DDS.
add_library(atc_agent STATIC agent_process.cc state_inbox.cc)
target_link_libraries(atc_agent PUBLIC atc_wire atc_cli atc_policy_cli PRIVATE atc_warnings)

add_executable(aircraft_agent main.cc)
target_link_libraries(aircraft_agent PRIVATE atc_agent atc_warnings)
