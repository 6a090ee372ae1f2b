find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the simulation core, the policies and the wire types.
add_executable(atc_unit_tests
  core/baseline_policies_test.cc
  core/bluesky_scn_test.cc
  core/cli_options_test.cc
  core/config_file_test.cc
  core/determinism_test.cc
  core/isa_test.cc
  core/kinematics_test.cc
  core/los_handling_test.cc
  core/observation_test.cc
  core/paired_tests_test.cc
  core/parallel_for_test.cc
  core/procedural_sector_test.cc
  core/reward_test.cc
  core/run_outputs_test.cc
  core/scenario_errors_test.cc
  core/schedule_test.cc
  core/spawn_schedule_test.cc
  core/stop_signal_test.cc
  core/surveillance_test.cc
  core/world_test.cc
  doda/adam_test.cc
  doda/doda_test.cc
  doda/gae_test.cc
  doda/gradient_test.cc
  doda/isa_levels_test.cc
  doda/small_matmul_test.cc
  doda/training_test.cc
  idl/round_trip_test.cc
  idl/sample_checks_test.cc
)
target_link_libraries(atc_unit_tests PRIVATE atc_airspace atc_doda atc_cli atc_policy_cli atc_msg GTest::gtest_main atc_warnings)
# The received-sample checks (idl/wire/sample_checks.h) live in atc_wire.
target_link_libraries(atc_unit_tests PRIVATE atc_wire)

# Unit tests of the runtime's parts (DDS types; real participants only in
# the participant-id and sweep-size tests, each on its own domain).
add_executable(atc_runtime_unit_tests
  runtime/discovery_test.cc
  runtime/event_loop_test.cc
  runtime/inbox_test.cc
  runtime/node_ids_test.cc
  runtime/peer_log_test.cc
  runtime/port_mapping_test.cc
  runtime/launch_args_test.cc
  runtime/security_test.cc
  runtime/sweep_gap_test.cc
  runtime/sweep_heartbeat_test.cc
  runtime/sweep_size_test.cc
  runtime/supervisor_parts_test.cc
  runtime/spawner_test.cc
  runtime/start_ledger_test.cc
)
target_include_directories(atc_runtime_unit_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(atc_runtime_unit_tests PRIVATE ATC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(atc_runtime_unit_tests PRIVATE atc_supervisor atc_agent atc_spawn_protocol atc_sim_parts GTest::gtest_main atc_warnings)
# Its DDS tests run in a network namespace of their own (isolate_net.sh).
set_target_properties(atc_runtime_unit_tests PROPERTIES CROSSCOMPILING_EMULATOR ${CMAKE_CURRENT_SOURCE_DIR}/isolate_exec.sh)
gtest_discover_tests(atc_runtime_unit_tests DISCOVERY_TIMEOUT 60)
gtest_discover_tests(atc_unit_tests DISCOVERY_TIMEOUT 60)
# The narrow-product kernel's tiles stay in vector registers at this ISA level.
add_test(NAME doda.kernel_no_spills COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doda/kernel_spills_test.sh
         ${CMAKE_BUILD_TYPE} $<TARGET_OBJECTS:atc_doda> COMMAND_EXPAND_LISTS)
set_tests_properties(doda.kernel_no_spills PROPERTIES SKIP_RETURN_CODE 77)

# Command-line behaviour of the executables, as a user meets it.
add_test(NAME cli.runner_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/runner_bad_input_test.sh
         $<TARGET_FILE:atc_run>)
add_test(NAME cli.runner_repeatable COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/runner_repeatable_test.sh
         $<TARGET_FILE:atc_run>)
add_test(NAME cli.runner_full_disk COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/runner_full_disk_test.sh
         $<TARGET_FILE:atc_run>)
add_test(NAME cli.runner_schedule COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/runner_schedule_test.sh
         $<TARGET_FILE:atc_run>)
# Tests run two at a time: each DDS test needs a domain of its own.
add_test(NAME tests.domains_unique COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/domains_unique_test.sh)

# A foreign participant for the tests: spoofed and garbage samples.
add_executable(atc_rogue runtime/rogue_publisher.cc)
target_link_libraries(atc_rogue PRIVATE atc_wire CLI11::CLI11 atc_warnings)
# An agent identity minted as the supervisor does (idl/wire/agent_minting.h).
add_executable(atc_mint runtime/security_mint.cc)
target_link_libraries(atc_mint PRIVATE atc_wire CLI11::CLI11 atc_warnings)
# An observer of atc/aircraft_state, the radar updates by aircraft.
add_executable(atc_observer runtime/state_observer.cc)
target_link_libraries(atc_observer PRIVATE atc_wire CLI11::CLI11 atc_warnings)

# Multi-process tests: real processes over real DDS, one domain id each.
foreach(_t lockstep_equals_inprocess noise_profile kill_agent sigterm bad_config foreign_input realtime_deadline
    supervisor_restart failed_run schedule_continue spawner hub_discovery no_sweep_retry)
  add_test(NAME runtime.${_t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runtime/${_t}_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(runtime.${_t} PROPERTIES TIMEOUT 300 LABELS runtime)
endforeach()
# DDS-Security (deploy/security): attacks on a secure run that must fail,
# and every kind of bad keystore refused before anything starts.
foreach(_t attacks bad_keystore)
  add_test(NAME security.${_t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runtime/security_${_t}_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(security.${_t} PROPERTIES TIMEOUT 300 LABELS runtime)
endforeach()

# The test LAN of network namespaces (deploy/lan/netns_lan.sh), no DDS: root
# only, skipped (exit 77) otherwise.
add_test(NAME lan.netns COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runtime/netns_lan_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(lan.netns PROPERTIES TIMEOUT 300 LABELS runtime SKIP_RETURN_CODE 77)
# Two minutes of soak with faults (kill, freeze, packet loss in a private
# network namespace): root only.
add_test(NAME runtime.soak COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runtime/soak_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(runtime.soak PROPERTIES TIMEOUT 400 LABELS runtime SKIP_RETURN_CODE 77)
# Runs across that LAN with real launchers and faults: root only.
foreach(_t three_hosts launcher_killed packet_loss partition secure insecure_attacks)
  add_test(NAME lan.${_t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runtime/lan_${_t}_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(lan.${_t} PROPERTIES TIMEOUT 600 LABELS runtime SKIP_RETURN_CODE 77)
endforeach()

# The experiment pipeline on a reduced grid: cells, ranges, kill and resume,
# distributed = in-process.
add_test(NAME experiment.pipeline COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment/pipeline_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(experiment.pipeline PROPERTIES TIMEOUT 600)
# The DODA study (issue 20) on a reduced grid: verdict and sweep files, pooled tables.
add_test(NAME experiment.doda_study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment/doda_study_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(experiment.doda_study PROPERTIES TIMEOUT 300)

# The architecture: no two source folders include each other, directly or
# through others; and the check itself finds a cycle planted in a copy.
add_test(NAME layout.no_include_cycle COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout/include_cycles.py ${PROJECT_SOURCE_DIR})
add_test(NAME layout.cycle_detected COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layout/cycle_detected_test.sh)

# Two test runs on one host at once: the same DDS tests twice, same domains.
add_test(NAME tests.parallel_suites COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel_suites_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(tests.parallel_suites PROPERTIES TIMEOUT 300 LABELS runtime SKIP_RETURN_CODE 77)
# The Debian package installed into a fresh root and run on a namespace
# LAN with the checkout hidden (install_deb_test.sh): root only.
add_test(NAME install.deb_on_fresh_root COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runtime/install_deb_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install.deb_on_fresh_root PROPERTIES TIMEOUT 300 LABELS runtime SKIP_RETURN_CODE 77)
# A non-Fast-DDS subscriber: Cyclone DDS, its type made by its own idlc from
# the project's IDL, reads atc/aircraft_state of a real run.
find_package(CycloneDDS QUIET)
# idlc is in cyclonedds-tools, which cyclonedds-dev only recommends: without
# it the test is skipped, not the whole configure failed.
find_program(ATC_CYCLONE_IDLC idlc)
if(CycloneDDS_FOUND AND ATC_CYCLONE_IDLC)
  enable_language(C)
  idlc_generate(TARGET atc_cyclone_types FILES ${PROJECT_SOURCE_DIR}/idl/aircraft_state.idl)
  add_executable(atc_cyclone_subscriber interop/cyclone_state_subscriber.c)
  target_link_libraries(atc_cyclone_subscriber PRIVATE atc_cyclone_types CycloneDDS::ddsc)
  add_test(NAME interop.cyclone_subscriber COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/cyclone_interop_test.sh
           ${PROJECT_BINARY_DIR} $<TARGET_FILE:atc_cyclone_subscriber> ${CMAKE_CURRENT_SOURCE_DIR}/interop/cyclone.xml)
else()
  add_test(NAME interop.cyclone_subscriber COMMAND sh -c "echo 'skipped: cyclonedds-dev or cyclonedds-tools (idlc) not installed (deploy/setup.sh installs both)'; exit 77")
endif()
set_tests_properties(interop.cyclone_subscriber PROPERTIES TIMEOUT 120 LABELS runtime SKIP_RETURN_CODE 77)
# Committed files name no path of the machine that made them.
add_test(NAME layout.no_machine_paths COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layout/no_machine_paths_test.sh ${PROJECT_SOURCE_DIR})

# atc_view: WebSocket protocol tests and the page in headless Chromium (tests/view/).
add_subdirectory(view)
