#include <gtest/gtest.h>

#include "airspace_sim/geo/isa.h"
#include "airspace_sim/geo/units.h"

namespace atc {
namespace {

// CAS 156 kt and 346 kt at FL250 give TAS 118.548 and 253.39 m/s (the ISA
// conversion of the original D2MAV-A environment, airspace_sim/README.md).
TEST(Isa, CasToTasAtFl250MatchesTheNormalisationConstants) {
  const double h = units::ft_to_m(25000);
  EXPECT_NEAR(isa::cas_to_tas(units::kts_to_mps(156), h), 118.548, 0.001);
  EXPECT_NEAR(isa::cas_to_tas(units::kts_to_mps(346), h), 253.39, 0.01);
}

TEST(Isa, TasToCasInvertsCasToTas) {
  for (double h : {0.0, 5000.0, 7620.0, 12000.0}) {
    for (double cas : {80.0, 130.0, 178.0}) {
      EXPECT_NEAR(isa::tas_to_cas(isa::cas_to_tas(cas, h), h), cas, 1e-9);
    }
  }
}

TEST(Isa, SeaLevelCasEqualsTas) { EXPECT_NEAR(isa::cas_to_tas(100.0, 0.0), 100.0, 1e-4); }

}  // namespace
}  // namespace atc
