# The supervisor process: starts and watches the processes of distributed runs.
add_library(atc_supervisor STATIC process/child_process.cc process/event_loop.cc process/spawner_client.cc launch_plan.cc result_collector.cc simulation_driver.cc supervisor.cc
  run_state.cc view_child.cc remote_launch.cc
  lan/host_directory.cc lan/launch_client.cc lan/host_launcher.cc lan/launch_args.cc lan/start_ledger.cc)
target_link_libraries(atc_supervisor PUBLIC atc_wire atc_cli atc_policy_cli PRIVATE atc_spawn_protocol nlohmann_json::nlohmann_json atc_warnings)

add_executable(supervisor main.cc)
target_link_libraries(supervisor PRIVATE atc_supervisor atc_warnings)

add_executable(atc_runtime_bench bench/runtime_bench.cc)
target_link_libraries(atc_runtime_bench PRIVATE atc_supervisor nlohmann_json::nlohmann_json CLI11::CLI11 atc_warnings)

add_executable(atc_soak soak/soak_main.cc soak/fault_injector.cc soak/resource_monitor.cc)
target_link_libraries(atc_soak PRIVATE atc_supervisor atc_warnings)

add_executable(atc_launcher lan/launcher_main.cc)
target_link_libraries(atc_launcher PRIVATE atc_supervisor atc_warnings)

# The floor the runtime bench compares against: one process, one participant.
add_executable(atc_participant_floor bench/participant_floor.cc)
target_link_libraries(atc_participant_floor PRIVATE atc_wire CLI11::CLI11 atc_warnings)

# The floor of lockstep fan-out without DDS: N processes over UDP loopback.
add_executable(atc_fanout_floor bench/fanout_floor.cc)
target_link_libraries(atc_fanout_floor PRIVATE Boost::headers CLI11::CLI11 atc_warnings)
