// The shared option checks: numbers that CLI11's own validators would let
// through (NaN, infinity, a negative seed) are refused with a message that
// names the option and the value.
#include "airspace_sim/cli/options.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace atc {
namespace {

/// Parses `--x VALUE` with `check` on a double option; returns the error text
/// ("" when accepted) and the value read.
std::string parse_number(const CLI::Validator& check, const std::string& value, double& out) {
  CLI::App app;
  app.add_option("--x", out)->check(check);
  std::vector<std::string> args{value, "--x"};  // CLI11 reads the vector from the back
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return {};
}

TEST(CliOptions, FiniteInRefusesNanInfinityAndOutOfRangeAndNamesTheValue) {
  double v = 0;
  for (const std::string bad : {"nan", "NaN", "inf", "-inf", "1e400", "abc", "", "0.001", "10001"}) {
    const std::string error = parse_number(finite_in(0.01, 10000.0), bad, v);
    EXPECT_NE(error.find("--x: must be a finite number in [0.01, 10000], got '" + bad + "'"), std::string::npos)
        << "'" << bad << "': " << error;
  }
  for (const std::string good : {"0.01", "1", "12.5", "10000"}) {
    EXPECT_EQ(parse_number(finite_in(0.01, 10000.0), good, v), "") << good;
    EXPECT_DOUBLE_EQ(v, std::stod(good));
  }
}

TEST(CliOptions, FinitePositiveAndNonNegativeDifferOnlyAtZero) {
  double v = 0;
  EXPECT_NE(parse_number(finite_positive(), "0", v).find("must be a finite number > 0, got '0'"), std::string::npos);
  EXPECT_EQ(parse_number(finite_non_negative(), "0", v), "");
  for (const std::string bad : {"nan", "inf", "-0.5"}) {
    EXPECT_NE(parse_number(finite_positive(), bad, v), "") << bad;
    EXPECT_NE(parse_number(finite_non_negative(), bad, v), "") << bad;
  }
  EXPECT_EQ(parse_number(finite_positive(), "1e-9", v), "");
  EXPECT_DOUBLE_EQ(v, 1e-9);
}

TEST(CliOptions, SeedsAreWholeNumbersAndTheirSpanMustNotWrap) {
  const auto parse_seed = [](const std::string& value, std::uint64_t& seed) -> std::string {
    CLI::App app;
    add_seed_option(app, seed, "seed");
    std::vector<std::string> args{value, "--seed"};
    try {
      app.parse(args);
    } catch (const CLI::ParseError& e) {
      return e.what();
    }
    return {};
  };
  std::uint64_t seed = 0;
  EXPECT_NE(parse_seed("-1", seed).find("got '-1'"), std::string::npos);
  EXPECT_NE(parse_seed("1.5", seed), "");
  EXPECT_EQ(parse_seed("18446744073709551615", seed), "");
  EXPECT_EQ(seed, 18446744073709551615ULL);
  EXPECT_THROW(check_seed_span(seed, 2), std::invalid_argument);
  EXPECT_NO_THROW(check_seed_span(seed, 1));
  EXPECT_NO_THROW(check_seed_span(18446744073709551614ULL, 2));
}

}  // namespace
}  // namespace atc
