# airspace_sim: the simulation core (no DDS) and, for the distributed
# runtime, the airspace_sim process (core + idl/wire, no neural network).
# The programs that fly policies (atc_run, atc_experiment) live in tools/.
add_library(atc_airspace STATIC
  detection/conflict_probe.cc
  detection/separation.cc
  episode/episode.cc
  episode/simulation_result.cc
  geo/isa.cc
  geo/local_projection.cc
  observation/observation.cc
  policy/baseline_policies.cc
  policy/policy.cc
  results/bluesky_export.cc
  results/run_outputs.cc
  reward/reward.cc
  routes/route_network.cc
  scenario/bluesky_scn.cc
  scenario/density.cc
  scenario/on_los.cc
  scenario/overrides.cc
  scenario/procedural.cc
  scenario/scenario_error.cc
  scenario/scenario_file.cc
  scenario/schedule_csv.cc
  scenario/synthetic.cc
  scenario/validate.cc
  sector/sector.cc
  stats/paired_tests.cc
  stats/summary_stats.cc
  surveillance/surveillance_model.cc
  surveillance/traffic_picture.cc
  traffic/kinematics.cc
  traffic/spawn_schedule.cc
  traffic/performance.cc
  util/atomic_file.cc
  util/data_dir.cc
  util/display_path.cc
  util/format.cc
  util/mapped_file.cc
  util/output_dir.cc
  util/log.cc
  util/progress_bar.cc
  util/stop_signal.cc
  world/world.cc
)
target_link_libraries(atc_airspace
  PUBLIC atc_root_include Eigen3::Eigen Boost::headers
  PRIVATE atc_warnings yaml-cpp nlohmann_json::nlohmann_json)

# Command-line options shared by every executable (sector, seeds, checks).
add_library(atc_cli STATIC cli/options.cc cli/config_file.cc cli/data_dir_option.cc)
target_link_libraries(atc_cli PUBLIC atc_airspace CLI11::CLI11 PRIVATE atc_warnings)

add_executable(atc_core_bench bench/core_bench.cc)
target_link_libraries(atc_core_bench PRIVATE atc_airspace atc_warnings)

# The airspace_sim process of the distributed runtime.
add_library(atc_sim_parts STATIC app/sim_process.cc app/advisory_inbox.cc)
target_link_libraries(atc_sim_parts PUBLIC atc_wire atc_cli PRIVATE nlohmann_json::nlohmann_json atc_warnings)
add_executable(airspace_sim app/main.cc)
target_link_libraries(airspace_sim PRIVATE atc_sim_parts atc_warnings)
