# doda: the D2MAV-A network, its PPO training and the DODA safety module
# (no DDS). The policy catalog joins learned and non-learned policies.
add_library(atc_doda STATIC
  catalog/policy_catalog.cc
)
target_link_libraries(atc_doda PUBLIC atc_airspace PRIVATE atc_warnings)
