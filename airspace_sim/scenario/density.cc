#include "airspace_sim/scenario/density.h"

namespace atc {

std::optional<InterArrival> density_preset(std::string_view name) {
  if (name == "default") return InterArrival{180.0, 360.0};
  if (name == "high") return InterArrival{156.0, 180.0};
  if (name == "low") return InterArrival{360.0, 600.0};
  return std::nullopt;
}

std::vector<std::string> density_names() { return {"default", "high", "low"}; }

}  // namespace atc
