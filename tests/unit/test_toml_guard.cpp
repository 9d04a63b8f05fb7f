// Issue 17 item 7: the toml++ 3.3.0 defects reachable from input are refused before toml++ sees
// the text (kernel/io/src/TomlGuard.cpp), with one error naming the file and line; valid files
// with non-ASCII text in strings and comments still read. These run under UBSan in the
// sanitizer pass: without the guard, the first three reach undefined behaviour in toml++.
#include <gtest/gtest.h>

#include <string>

#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"

using namespace whirl;

namespace {

/// The InputError message readModelText gives for `text` ("" if it reads).
std::string errorOf(const std::string& text) {
  try {
    readModelText(text, "guard.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kModel = R"([model]
name = "shaft"
units = "si"
[[material]]
density = 7850.0
elastic_modulus = 2.1e11
shear_modulus = 8.1e10
[[segment]]
length = 1.0
outer_diameter = 0.05
count = 2
)";

}  // namespace

TEST(TomlGuard, RefusesATableHeaderWithThreeBrackets) {
  const std::string e = errorOf(kModel + "[[[1]]]\n");
  EXPECT_NE(e.find("guard.toml:12: a table header opens with '[[['"), std::string::npos) << e;
}

// Found by fuzz_model (tests/fuzz): a header whose first character cannot start a key.
TEST(TomlGuard, RefusesATableHeaderThatCannotStartAKey) {
  for (const std::string header : {"[{", "[{a}]", "[=]", "[.a]", "[#]", "[", "[ {", "[[{", "[[ [a]]", "[[=]]", "[]"}) {
    const std::string e = errorOf(kModel + header + "\n");
    EXPECT_NE(e.find("guard.toml:12: a table header must start with a key"), std::string::npos) << header << ": " << e;
  }
  // quoted and bare keys, with blanks, still read as headers
  for (const std::string ok : {"[ disk ]", "[\"a b\"]", "['x']", "[[ segment ]]", "[-a]", "[_1]"}) {
    const std::string e = errorOf(kModel + ok + "\n");
    EXPECT_EQ(e.find("a table header"), std::string::npos) << ok << ": " << e;
  }
}

// Found by fuzz_model and fuzz_isolator: a closer of the other kind, a time without its digit.
TEST(TomlGuard, RefusesMismatchedClosersAndATimeWithoutItsDigit) {
  for (const std::string value : {"[}", "[1, }", "[44.9, }]", "{a = 1]", "[[1, 2}]"}) {
    const std::string e = errorOf(kModel + "a = " + value + "\n");
    EXPECT_NE(e.find("guard.toml:12: a '"), std::string::npos) << value << ": " << e;
    EXPECT_NE(e.find("closes a"), std::string::npos) << value << ": " << e;
  }
  // fuzz_isolator's second 10^6 run: a date, a blank and a digit that starts no time
  for (const std::string value : {"1979-04-27 7 50.0", "1979-04-27 07", "1979-04-27 0:00"}) {
    const std::string e = errorOf(kModel + "a = " + value + "\n");
    EXPECT_NE(e.find("guard.toml:12: a date followed by a blank and a digit"), std::string::npos) << value << ": " << e;
  }
  for (const std::string value : {"1989-05-27Tn2:00Z", "1989-05-27t", "1989-05-27T"}) {
    const std::string e = errorOf(kModel + "a = " + value + "\n");
    EXPECT_NE(e.find("guard.toml:12: a date-time whose time does not start with a digit"), std::string::npos)
        << value << ": " << e;
  }
  // valid dates, times, nested arrays and inline tables pass the guard (toml++ reads them; the
  // model reader then refuses the unknown key, which is not a guard message)
  for (const std::string value : {"1979-05-27T07:32:00Z", "1979-05-27t07:32:00", "1979-05-27", "1979-05-27 07:32:00",
                                  "[1979-05-27, 2]", "[[1], {b = [2]}]",
                                  "{c = {d = [1, [2]]}}"}) {
    const std::string e = errorOf(kModel + "[extra]\na = " + value + "\n");
    EXPECT_EQ(e.find("closes a"), std::string::npos) << value << ": " << e;
    EXPECT_EQ(e.find("date-time"), std::string::npos) << value << ": " << e;
  }
}

TEST(TomlGuard, RefusesANonAsciiCharacterAfterAValue) {
  const std::string e = errorOf("a = 1\xc3\xa9\n");  // a = 1é
  EXPECT_NE(e.find("guard.toml:1: a non-ASCII character outside a string or comment"), std::string::npos) << e;
  const std::string top = errorOf("\n\xcc\xaa");  // upstream issue 295's input, on line 2
  EXPECT_NE(top.find("guard.toml:2: a non-ASCII character outside"), std::string::npos) << top;
}

TEST(TomlGuard, RefusesNonAsciiAfterALineEndingBackslash) {
  // upstream issue 190: s = """\<newline>§"""
  const std::string e = errorOf("s = \"\"\"\\\n\xc2\xa7\"\"\"\n");
  EXPECT_NE(e.find("guard.toml:2: a non-ASCII character right after a line-ending backslash"), std::string::npos) << e;
}

// Found by fuzz_isolator's 10^6 run (after 364,383 executions): an escape backslash before a
// non-ASCII character in a multi-line basic string reaches TOML_UNREACHABLE (toml++ tests it
// for whitespace); refused in single-line strings too (an invalid escape anyway).
// fuzz_isolator after fix 9: "2 = 1u-='colatoz" + U+FEED: a quote after a second '=' inside a
// bare value, opening a string that never ends.
TEST(TomlGuard, RefusesASecondEqualsSignAndAnUnterminatedString) {
  const std::string e = errorOf(kModel + "a = 1u-='colatoz\xef\xbb\xad\n");
  EXPECT_NE(e.find("guard.toml:12: a second '=' on the line"), std::string::npos) << e;
  const std::string u = errorOf(kModel + "a = 'colatoz\xef\xbb\xad\n");
  EXPECT_NE(u.find("guard.toml:12: a string that does not end on its line"), std::string::npos) << u;
  // inline tables and '=' inside strings are fine
  const std::string ok = errorOf(kModel + "[extra]\na = {b = 1, c = 'x = y'}\nd = \"=\"\n");
  EXPECT_EQ(ok.find("second '='"), std::string::npos) << ok;
  EXPECT_EQ(ok.find("does not end"), std::string::npos) << ok;
}

// fuzz_isolator after fix 10 (880,051 executions): "it = 14[" + three quotes + non-ASCII: a
// bracket glued to a bare value, opening a multi-line string that never ends.
TEST(TomlGuard, RefusesAGluedBracketAndAnUnendedMultiLineString) {
  const std::string e = errorOf(kModel + "it = 14['''\xd3\x9c\n");
  EXPECT_NE(e.find("guard.toml:12: a '[' after '4'"), std::string::npos) << e;
  const std::string u = errorOf(kModel + "it = '''abc\n");
  EXPECT_NE(u.find("a multi-line string that does not end"), std::string::npos) << u;
}

TEST(TomlGuard, RefusesABackslashBeforeANonAsciiCharacter) {
  for (const std::string value : {"\"\"\"a.\\\\\\\xef\xb3\xbf\\\\x\"\"\"", "\"\"\"a\\  \xc3\xa9\"\"\"", "\"x\\\xc3\xa9\""}) {
    const std::string e = errorOf(kModel + "a = " + value + "\n");
    EXPECT_NE(e.find("guard.toml:12: a backslash before a non-ASCII character"), std::string::npos) << value << ": " << e;
  }
  // an escaped backslash before a non-ASCII character is fine
  const std::string ok = errorOf(kModel + "[extra]\na = \"x\\\\\xc3\xa9\"\n");
  EXPECT_EQ(ok.find("backslash"), std::string::npos) << ok;
}

TEST(TomlGuard, RefusesMalformedUtf8InStringsAndComments) {
  for (const std::string& bad : {std::string("name = \"\xff\"\n"), std::string("# \xc0\xaf overlong\n"),
                                 std::string("name = '\xed\xa0\x80'\n"), std::string("name = \"\xe2\x82\"\n")}) {
    const std::string e = errorOf(bad);
    EXPECT_NE(e.find("guard.toml:1: malformed UTF-8"), std::string::npos) << e;
  }
}

TEST(TomlGuard, ValidNonAsciiTextAndNestedArraysStillRead) {
  // non-ASCII in comments and in every kind of string; an array of arrays that starts lines
  // with '[[' inside a value (not a header)
  const std::string text = "# Läufer für die Prüfung: 30 µm\n" + kModel +
                           "[[disk]]\nname = \"Scheibe \xc2\xa7 1\"  # ü\nstation = 2\nmass = 5.0\n"
                           "[[bearing]]\nname = '''Lager\nlinks é'''\nstation = 1\nmodel = \"linear\"\nk = 1e7\n"
                           "[[bearing]]\nname = \"\"\"rechts \\\n  ok é\"\"\"\nstation = 3\nmodel = \"linear\"\nk = 1e7\n";
  RotorModel m;
  ASSERT_NO_THROW(m = readModelText(text, "guard.toml"));
  ASSERT_EQ(m.bodies.size(), 1u);
  EXPECT_EQ(m.bodies[0].name, "Scheibe \xc2\xa7 1");
  ASSERT_EQ(m.bearings.size(), 2u);
  EXPECT_EQ(m.bearings[1].name, "rechts ok \xc3\xa9");
  // a nested array value spanning lines is not a header
  const std::string e = errorOf(kModel + "[model2]\nx = [\n[[1]],\n]\n");
  EXPECT_EQ(e.find("[[["), std::string::npos) << e;
  EXPECT_EQ(e.find("non-ASCII"), std::string::npos) << e;
}
