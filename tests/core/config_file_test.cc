#include "airspace_sim/cli/config_file.h"

#include <gtest/gtest.h>

#include <string>

namespace atc {
namespace {

/// The line and message of the error parsing `text` raises ("" if none).
std::string error_of(std::string_view text) {
  try {
    parse_config_text(text);
  } catch (const ConfigFileError& e) {
    return std::to_string(e.line()) + ": " + e.what();
  }
  return "";
}

TEST(ConfigFile, ReadsTheTomlAConfigurationNeeds) {
  const auto entries = parse_config_text(
      "# a comment\n"
      "case = \"B\"   # trailing comment\r\n"
      "\n"
      "qos = 'deploy/qos/#1.xml'\n"
      "policy = \"da+do \\u00e9\\\"\\\\\"\n"
      "sims = 1_000\n"
      "doda-p = -0.2e-1\n"
      "realtime = true\n"
      "list = [ 1, \"two\",   # comment\n"
      "   3.5, ]\n");
  ASSERT_EQ(entries.size(), 7u);
  EXPECT_EQ(entries[0].key, "case");
  EXPECT_EQ(entries[0].line, 2);
  EXPECT_EQ(entries[0].values, std::vector<std::string>{"B"});
  EXPECT_EQ(entries[1].values, std::vector<std::string>{"deploy/qos/#1.xml"});  // '#' in quotes is no comment
  EXPECT_EQ(entries[2].values, std::vector<std::string>{"da+do \xC3\xA9\"\\"});
  EXPECT_EQ(entries[3].values, std::vector<std::string>{"1000"});
  EXPECT_EQ(entries[3].kind, ConfigEntry::Kind::kNumber);
  EXPECT_EQ(entries[4].values, std::vector<std::string>{"-0.2e-1"});
  EXPECT_EQ(entries[5].kind, ConfigEntry::Kind::kBool);
  EXPECT_EQ(entries[6].kind, ConfigEntry::Kind::kList);
  EXPECT_EQ(entries[6].line, 9);
  EXPECT_EQ(entries[6].values, (std::vector<std::string>{"1", "two", "3.5"}));
}

TEST(ConfigFile, EveryErrorNamesItsLine) {
  EXPECT_EQ(error_of("case = \"B\"\nsims = [1\n"), "2: the list of 'sims' is not closed: a ] is missing");
  EXPECT_EQ(error_of("sims = [1,\n2\n"), "1: the list of 'sims' is not closed: a ] is missing");
  EXPECT_EQ(error_of("sims = [1\n\npolicy = \"hold\"\n"),
            "1: the list of 'sims' is not closed: a ] is missing (line 3 is the next key)");
  EXPECT_EQ(error_of("sims = [1,\npolicy = \"hold\"\n"),
            "1: the list of 'sims' is not closed: a ] is missing (line 2 is the next key)");
  EXPECT_EQ(error_of("sims = [1 2]\n"), "1: expected , or ] in the list of 'sims', got '2]'");
  EXPECT_EQ(error_of("\ncase = B\n"),
            "2: 'case': 'B' is not a value (a string needs quotes: \"...\"; a number, digits; a flag, true or false)");
  EXPECT_EQ(error_of("case = \"B\n"), "1: 'case': the string is not closed on its line (a \" is missing)");
  EXPECT_EQ(error_of("sims =\n"), "1: 'sims' has no value after =");
  EXPECT_EQ(error_of("realtime\n"), "1: 'realtime' has no value: write realtime = VALUE");
  EXPECT_EQ(error_of("a\n\n[run]\n"), "1: 'a' has no value: write a = VALUE");
  EXPECT_EQ(error_of("[run]\n"), "1: tables ([...]) are not used: every key is an option name, at the top level");
  EXPECT_EQ(error_of("run.sims = 1\n"), "1: 'run.sims = 1': dotted keys are not used: a key is an option name without --");
  EXPECT_EQ(error_of("sims = 1 2\n"), "1: unexpected '2' after the value of 'sims'");
  EXPECT_EQ(error_of("sims = 010\n").substr(0, 20), "1: 'sims': '010' is ");
  EXPECT_EQ(error_of("case = \"\\n\"\n"), "1: 'case': \\n is a control character, not allowed in a value");
  EXPECT_EQ(error_of("case = \"\\u0007\"\n"), "1: 'case': \\u0007 is a control character, not allowed in a value");
  EXPECT_EQ(error_of("case = \"\\q\"\n").substr(0, 28), "1: 'case': unknown escape \\q");
  EXPECT_EQ(error_of("s = \"\"\"x\"\"\"\n"), "1: 's': multi-line strings are not used");
  EXPECT_EQ(error_of("s = {a = 1}\n"), "1: 's': inline tables ({...}) are not used");
  EXPECT_EQ(error_of("s = [[1]]\n"), "1: 's': lists of lists are not used");
  EXPECT_EQ(error_of("a = 1\nb = \"\x1b[31m\"\n"), "2: control character 0x1B (a TOML file has none but tabs and line ends)");
  EXPECT_EQ(error_of("a = 1\rb = 2\n"), "1: control character 0x0D (a TOML file has none but tabs and line ends)");
}

TEST(ConfigFile, QuotesAreShortAndWholeCharacters) {
  const std::string long_value = "case = " + std::string(30, 'x') + "\xC3\xA9" + std::string(30, 'y') + "\n";
  const std::string e = error_of(long_value);
  EXPECT_NE(e.find("'" + std::string(30, 'x') + "\xC3\xA9" + std::string(8, 'y') + "...'"), std::string::npos) << e;
}

}  // namespace
}  // namespace atc
