// Input that is not YAML text, and numbers that are not finite (issue 21, item 3): an InputError
// naming the file and where, instead of the YAML parser's raw byte or "expected a number".
#include <gtest/gtest.h>

#include <string>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"

namespace inpipe::config {
namespace {

const std::string kSource = INPIPE_SOURCE_DIR;
const std::string kRobots = kSource + "/robots";

// The InputError a scenario text (with the repository's robot) gives, or a failure.
InputError scenario_error(const std::string& yaml) {
  try {
    load_scenario_text("robot: {file: smartcrawler.yaml}\n" + yaml, "test.yaml", kRobots);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return InputError("", "", "");
}

TEST(TextErrors, AControlCharacterIsNamedByByteLineAndColumn) {
  const InputError e = scenario_error("name: x\npipe: {length_m: 3}\n  \x01\x02 junk\n");
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.key_path(), "");
  // The robot line is 33 bytes, then 8 and 20: the 0x01 is byte 33 + 8 + 20 + 2 = 63, at line 4, column 3.
  EXPECT_EQ(e.detail(),
            "not a text file: byte 63 (0x01, at line 4, column 3) is a control character; inpipe's files are YAML "
            "text (UTF-8, no control characters but tab and line breaks)");
}

TEST(TextErrors, ANulByteAndBytesThatAreNotUtf8AreRefused) {
  EXPECT_NE(scenario_error(std::string("name: a\0b\n", 10)).detail().find("byte 40 (0x00, at line 2, column 8) is a control character"),
            std::string::npos);
  // A Latin-1 degree sign, a lone continuation byte, a cut 3-byte sequence, an overlong '/', a surrogate.
  for (const std::string& bad : {std::string("# \xb0\n"), std::string("# \x80\n"), std::string("# \xe2\x82"),
                                 std::string("# \xc0\xaf\n"), std::string("# \xed\xa0\x80\n")}) {
    const InputError e = scenario_error(bad);
    EXPECT_NE(e.detail().find("(0x" ), std::string::npos) << e.what();
    EXPECT_NE(e.detail().find("at line 2, column 3) is not UTF-8"), std::string::npos) << e.what();
  }
}

TEST(TextErrors, UTF8TextWithTabsAndCarriageReturnsStillLoads) {
  EXPECT_NO_THROW(load_scenario_text("robot: {file: smartcrawler.yaml}\r\n# 30 \xc2\xb0, \xe2\x80\x9cquoted\xe2\x80\x9d, \xf0\x9f\x98\x80\r\n"
                                     "name: utf8\t# a tab\r\n",
                                     "test.yaml", kRobots));
}

// A binary file of the repository given where a scenario is expected: its path and first bad byte.
TEST(TextErrors, AnOctreeGivenAsAScenarioNamesItsFile) {
  const std::string bt = kSource + "/obstacles/mound_15mm_14in.bt";
  try {
    load_scenario_file(bt);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), bt);
    EXPECT_NE(e.detail().find("not a text file: byte "), std::string::npos) << e.what();
  }
}

TEST(TextErrors, NotANumberAndInfinitiesAskForAFiniteNumber) {
  for (const std::string v : {".nan", ".NaN", ".NAN"}) {
    const InputError e = scenario_error("goal: {speed_mps: " + v + "}\n");
    EXPECT_EQ(e.key_path(), "goal.speed_mps");
    EXPECT_EQ(e.detail(), "expected a finite number, got " + v + " (not a number)");
  }
  for (const std::string v : {".inf", "-.Inf", "+.INF"}) {
    const InputError e = scenario_error("pipe: {inner_diameter_in: 14, length_m: " + v + "}\n");
    EXPECT_EQ(e.key_path(), "pipe.length_m");
    EXPECT_EQ(e.detail(), "expected a finite number, got " + v + " (infinite)");
  }
  // Quoted, it is a string, as before.
  EXPECT_EQ(scenario_error("pipe: {inner_diameter_in: 14, length_m: \".nan\"}\n").detail(),
            "expected a number, got the quoted string \".nan\"");
}

}  // namespace
}  // namespace inpipe::config
