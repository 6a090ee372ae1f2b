# doda: the D2MAV-A network, its PPO training and the DODA safety module
# (no DDS). The policy catalog joins learned and non-learned policies.
add_library(atc_doda STATIC
  catalog/policy_catalog.cc
  nn/init.cc
  nn/model_file.cc
  nn/network.cc
  nn/small_matmul.cc
  train/ppo.cc
  train/rollout.cc
  train/checkpoint.cc
  train/trainer.cc
  voting/doda_config.cc
  voting/doda_policy.cc
  voting/state_augmentation.cc
  voting/vote.cc
)
# One fused multiply-add per term in the small kernel (its header says why).
set_source_files_properties(nn/small_matmul.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast")
target_link_libraries(atc_doda PUBLIC atc_airspace PRIVATE atc_warnings nlohmann_json::nlohmann_json Threads::Threads ZLIB::ZLIB)

# The policy's command-line options, for the programs that fly policies.
add_library(atc_policy_cli STATIC catalog/policy_options.cc)
target_link_libraries(atc_policy_cli PUBLIC atc_doda CLI11::CLI11 PRIVATE atc_warnings)

add_executable(atc_train train/train_main.cc)
target_link_libraries(atc_train PRIVATE atc_doda atc_cli atc_warnings)

add_executable(atc_decision_bench bench/decision_bench.cc)
target_link_libraries(atc_decision_bench PRIVATE atc_doda atc_warnings)

add_executable(atc_decisiveness bench/decisiveness.cc)
target_link_libraries(atc_decisiveness PRIVATE atc_doda atc_warnings)
