// Regression tests of the inputs the libFuzzer targets found (tests/fuzz/, docs/validation.md,
// "Fuzzing"): each feeds the saved input to the reader and expects the one InputError the
// reader promises. Each comment says where the fix is.
#include <gtest/gtest.h>

#include <string>

#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"

using namespace whirl;

namespace {

/// The InputError message readModelText gives for `text`, "(reads)" if it reads, or the
/// type of anything else it throws.
std::string errorOf(const std::string& text) {
  try {
    readModelText(text, "fuzz.toml");
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "(reads)";
}

}  // namespace

// fuzz_model, first run (2026-12-20): "[{" reaches toml++ 3.3.0's parse_key with a character
// that can start no key, violating its assumption `is_bare_key_character(*cp) ||
// is_string_delimiter(*cp)` (an assert failure with assertions on, undefined behaviour under
// NDEBUG, like the "[[[" TomlGuard.cpp refuses). Any table header whose first non-blank after
// "[" or "[[" is not A-Za-z0-9_-, a quote or "]" does it. The fix belongs in
// kernel/io/src/TomlGuard.cpp (refuses such headers before toml++ parses them; fixed 2026-12-20) (tests/fuzz/FuzzSupport.hpp,
// knownTomlGuardGap, keeps the fuzz targets past it).
TEST(FuzzRegression, TableHeaderThatCannotStartAKeyIsRefusedBeforeToml) {
  for (const std::string header : {"[{", "[{a}]", "[=]", "[.a]", "[#]", "[", "[ {", "[[{", "[[ [a]]", "[[=]]"}) {
    SCOPED_TRACE(header);
    const std::string message = errorOf("[model]\nunits = \"si\"\n" + header + "\n");
    EXPECT_EQ(message.rfind("fuzz.toml:3: ", 0), 0u) << message;
  }
}

// fuzz_model (373,662 executions) and fuzz_isolator (2026-12-20): two more toml++ 3.3.0
// assumption violations TomlGuard.cpp lets through (assert failures with assertions on,
// undefined behaviour under NDEBUG): a date-time whose time part does not start with a digit
// after the 'T' (parse_time: `is_decimal_digit(*cp)`), and an array element that starts with a
// value terminator '}' (parse_value: `!is_value_terminator(*cp)`). Fix in
// kernel/io/src/TomlGuard.cpp (fixed 2026-12-20).
TEST(FuzzRegression, ValuesTomlppMisparsesAreRefusedBeforeToml) {
  // third runs (model 361,123 executions, isolator 92,864): "0991-02-=7 0" (a broken date,
  // then a blank and a digit) reaches the same parse_value assumption by another path
  for (const std::string value : {"1989-05-27Tn2:00Z", "[}", "[1, }", "[44.9, }]", "0991-02-=7 0"}) {
    SCOPED_TRACE(value);
    const std::string message = errorOf("[model]\nunits = \"si\"\na = " + value + "\n");
    EXPECT_EQ(message.rfind("fuzz.toml:3: ", 0), 0u) << message;
  }
}

// fuzz_model (10,179 executions of its second run) and fuzz_isolator (503,910), 2026-12-20: a
// quote inside a bare value followed by a non-ASCII character (`a = 1'` + U+0422) passes
// TomlGuard.cpp, which takes the quote for the start of a string, and reaches TOML_UNREACHABLE
// in is_non_ascii_horizontal_whitespace through toml++'s value scan (UBSan: "execution reached
// an unreachable program point"): the defect item 7 guards against, by another path. Fix in
// kernel/io/src/TomlGuard.cpp (a quote opens a string only where a value or key can start);
// fixed 2026-12-20.
TEST(FuzzRegression, NonAsciiAfterAQuoteInsideABareValueIsRefused) {
  for (const std::string value : {"1'\xd0\xa2", "1\"\xd0\xa2", "+y.ha'\xc8\x90lf"}) {
    SCOPED_TRACE(value);
    const std::string message = errorOf("[model]\nunits = \"si\"\na = " + value + "\n");
    EXPECT_EQ(message.rfind("fuzz.toml:3: ", 0), 0u) << message;
  }
}
