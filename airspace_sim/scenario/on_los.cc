#include "airspace_sim/scenario/on_los.h"

namespace atc {

const char* on_los_name(OnLos on_los) { return on_los == OnLos::kContinue ? "continue" : "remove"; }

std::optional<OnLos> on_los_from_name(std::string_view name) {
  if (name == "remove") return OnLos::kRemove;
  if (name == "continue") return OnLos::kContinue;
  return std::nullopt;
}

}  // namespace atc
