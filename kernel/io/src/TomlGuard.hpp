#pragma once
/// @file TomlGuard.hpp
/// Rejects, before toml++ parses a document, the inputs on which toml++ 3.3.0 (Debian bookworm)
/// has undefined behaviour (issue 17 item 7):
/// - a non-ASCII code point where the parser tests for whitespace reaches TOML_UNREACHABLE in
///   is_non_ascii_horizontal_whitespace (upstream issues 190 and 295; fixed upstream by PR 305,
///   merged 2026-07, in no Debian package yet). TOML allows non-ASCII only inside strings and
///   comments, so outside them it is refused as the syntax error it is; inside a multi-line basic
///   string it is refused right after a line-ending backslash (the one place toml++ skips
///   whitespace inside a string, issue 190), which valid TOML allows but no Whirl file needs;
/// - a table header that opens with three brackets (`[[[`) or whose first character after `[`
///   or `[[` (and blanks) cannot start a key (`[{`, `[=`, `[`), which violate an assumption of
///   parse_key (an assertion in debug builds, undefined behaviour otherwise; found by fuzzing);
/// - a closing bracket of the other kind (`[}`, `[1, }`, `{]`), and a date-time whose time does
///   not start with a digit after the `T` (`1989-05-27Tn2:00Z`): both violate assumptions of
///   parse_value and parse_time (found by fuzzing);
/// - malformed UTF-8 (overlong forms, surrogates, truncated sequences), which TOML forbids.
/// The guard can be removed once the oldest toml++ Whirl builds against contains PR 305 and
/// handles `[[[` (checked by tests/unit/test_toml_guard.cpp under UBSan: remove the guard call
/// and run them).
#include <string>

namespace whirl::io {

/// Throws InputError "NAME:LINE: ..." for the first such construct of `text`.
void guardTomlText(const std::string& text, const std::string& name);

}  // namespace whirl::io
