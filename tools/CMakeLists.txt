# tools: the programs above the libraries, which fly policies in process
# (atc_run) and run grids of them, in process or distributed (atc_experiment).
add_executable(atc_run run/main.cc)
target_link_libraries(atc_run PRIVATE atc_airspace atc_doda atc_cli atc_policy_cli atc_wire Threads::Threads atc_warnings)

add_executable(atc_experiment experiment/main.cc experiment/experiment_spec.cc experiment/cell_runner.cc
               experiment/report.cc)
target_link_libraries(atc_experiment PRIVATE atc_airspace atc_doda atc_cli atc_policy_cli atc_wire atc_supervisor
                      yaml-cpp nlohmann_json::nlohmann_json Threads::Threads atc_warnings)
