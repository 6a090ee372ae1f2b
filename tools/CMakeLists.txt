# tools: the programs above the libraries, which fly policies in process
# (atc_run) and run grids of them, in process or distributed (atc_experiment).
add_executable(atc_run run/main.cc)
target_link_libraries(atc_run PRIVATE atc_airspace atc_doda atc_cli atc_policy_cli atc_wire Threads::Threads atc_warnings)

add_executable(atc_experiment experiment/main.cc experiment/experiment_spec.cc experiment/cell_runner.cc
               experiment/report.cc experiment/fingerprint.cc experiment/verify.cc experiment/output_choice.cc)
target_link_libraries(atc_experiment PRIVATE atc_airspace atc_doda atc_cli atc_policy_cli atc_wire atc_supervisor
                      yaml-cpp nlohmann_json::nlohmann_json Threads::Threads atc_warnings)

# Questions across experiments: DODA gains per agent and pooled, parameter sweeps.
add_library(atc_study STATIC study/cell_scores.cc study/pooling.cc)
target_link_libraries(atc_study PUBLIC atc_airspace PRIVATE nlohmann_json::nlohmann_json atc_warnings)
add_executable(atc_study_tool study/main.cc)
set_target_properties(atc_study_tool PROPERTIES OUTPUT_NAME atc_study)
target_link_libraries(atc_study_tool PRIVATE atc_study CLI11::CLI11 atc_warnings)

# atc_view: the sector in a browser, live or replayed (tools/view/README.md).
add_subdirectory(view)
