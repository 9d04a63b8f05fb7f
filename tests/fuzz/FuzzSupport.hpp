#pragma once
/// @file FuzzSupport.hpp
/// Shared by the libFuzzer targets: the input as text, a scratch file for the readers that
/// take a path, and the one rule of every target: a whirl::Error is the expected answer to a
/// bad input, anything else escaping a reader (another exception, a crash, a sanitizer
/// report) is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace whirl::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A file of this process in the temporary folder holding `content`; its path.
inline std::string scratchFile(const std::string& stem, const std::string& content) {
  // /dev/shm (memory) if there is one: the study target writes a file per input
  static const std::string dir =
      std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path().string();
  const std::string path = dir + "/whirl-fuzz-" + std::to_string(::getpid()) + "-" + stem;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write scratch file %s\n", path.c_str());
    std::abort();
  }
  return path;
}

/// The targets skip the inputs of the findings below only with WHIRL_FUZZ_SKIP_KNOWN=1: every
/// one is fixed (TomlGuard.cpp, the deck reader and converter) and has a regression test, so by
/// default the fuzzers test the fixes too. The filters stay for bisecting an old build.
inline bool keepKnown() {
  static const bool keep = [] {
    const char* v = std::getenv("WHIRL_FUZZ_SKIP_KNOWN");
    return !(v && std::string(v) == "1");
  }();
  return keep;
}

/// True if `toml` holds a table header that TomlGuard.cpp lets through although toml++ 3.3.0
/// reaches an assumption violation on it (undefined behaviour with NDEBUG, an assert failure
/// here): a line whose first non-blank is '[' (or "[[") followed, after optional blanks, by a
/// character that can start no key: not A-Za-z0-9_-, a quote or ']' ("[{", "[=", "[.", "[" at
/// the end of a line, "[[ ["). Found by fuzz_model on its first run (docs/validation.md,
/// "Fuzzing"); the TOML targets skip such inputs so that the fuzzer can look past this one
/// known finding. WHIRL_FUZZ_SKIP_KNOWN=1 in the environment turns the filter on (fixed since;
/// by default nothing is skipped). Remove once TomlGuard.cpp refuses these headers.
inline bool knownTomlGuardGap(const std::string& toml) {
  if (keepKnown()) return false;
  auto blank = [](char c) { return c == ' ' || c == '\t'; };
  auto keyStart = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '"' || c == '\'' || c == ']';
  };
  const std::size_t n = toml.size();
  for (std::size_t line = 0; line < n;) {
    std::size_t i = line;
    while (i < n && blank(toml[i])) ++i;
    if (i < n && toml[i] == '[') {
      const std::size_t open = i++;
      bool had_blank = false;
      while (i < n && blank(toml[i])) ++i, had_blank = true;
      if (i < n && toml[i] == '[' && !had_blank) {
        ++i;
        while (i < n && blank(toml[i])) ++i;
      }
      const bool guarded = toml.compare(open, 3, "[[[") == 0;  // TomlGuard.cpp refuses these
      if (i < n && !keyStart(toml[i]) && !(had_blank && toml[i] == '[') && !guarded) return true;
    }
    const std::size_t eol = toml.find('\n', line);
    if (eol == std::string::npos) break;
    line = eol + 1;
  }
  return false;
}

/// True if `toml` holds one of the values on which toml++ 3.3.0 violates an assumption
/// and TomlGuard.cpp lets through (docs/validation.md, "Fuzzing", findings 4-7): a date
/// "dddd-dd-dd" followed by 'T' or 't' and a non-digit (parse_time), or a '}' that follows '['
/// or ',' across blanks and line ends (parse_value). Conservative: a few valid inputs are
/// skipped too. WHIRL_FUZZ_SKIP_KNOWN=1 skips them; fixed since; remove once the guard refuses them.
inline bool knownTomlValueGap(const std::string& toml) {
  if (keepKnown()) return false;
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  const std::size_t n = toml.size();
  for (std::size_t i = 0; i + 9 < n; ++i) {  // finding 7: "dddd-dd-" not followed by two digits
    const bool prefix = digit(toml[i]) && digit(toml[i + 1]) && digit(toml[i + 2]) && digit(toml[i + 3]) &&
                        toml[i + 4] == '-' && digit(toml[i + 5]) && digit(toml[i + 6]) && toml[i + 7] == '-';
    if (prefix && !(digit(toml[i + 8]) && digit(toml[i + 9]))) return true;
  }
  for (std::size_t i = 0; i + 11 < n; ++i) {
    const bool date = digit(toml[i]) && digit(toml[i + 1]) && digit(toml[i + 2]) && digit(toml[i + 3]) &&
                      toml[i + 4] == '-' && digit(toml[i + 5]) && digit(toml[i + 6]) && toml[i + 7] == '-' &&
                      digit(toml[i + 8]) && digit(toml[i + 9]);
    if (date && (toml[i + 10] == 'T' || toml[i + 10] == 't') && !digit(toml[i + 11])) return true;
  }
  // finding 6: a quote inside a bare value (`a = 1'` and a non-ASCII character): TomlGuard.cpp
  // takes it for the start of a string and lets the non-ASCII character after it through;
  // toml++'s value scan does not and reaches TOML_UNREACHABLE. Skipped: a quote after a
  // character that cannot precede a string, in an input with a byte >= 0x80.
  bool non_ascii = false, inner_quote = false;
  for (std::size_t i = 0; i < n; ++i) {
    const char c = toml[i];
    non_ascii = non_ascii || static_cast<unsigned char>(c) >= 0x80;
    if ((c == '\'' || c == '"') && i > 0) {
      const char p = toml[i - 1];
      inner_quote = inner_quote || !(p == ' ' || p == '\t' || p == '\n' || p == '=' || p == '[' || p == ',' ||
                                     p == '{' || p == '.' || p == '\'' || p == '"');
    }
  }
  if (non_ascii && inner_quote) return true;
  char last = 0;  // the last character that is not a blank or a line end
  for (const char c : toml) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') continue;
    if (c == '}' && (last == '[' || last == ',')) return true;
    last = c;
  }
  return false;
}

/// True if `deck` holds a byte that is not printable ASCII, a tab or a line end. The converter
/// copies Card 2 (identification and title) unchecked into the model's TOML (a comment and the
/// name string), where a control character or malformed UTF-8 (a byte >= 0x80, or a UTF-8
/// character cut at column 16 or 80) makes the converted model fail to read back. Found by
/// fuzz_deck on its first run (docs/validation.md, "Fuzzing"); skipped so that the fuzzer can
/// look past it (WHIRL_FUZZ_SKIP_KNOWN=1 skips them; fixed since). Remove once the deck reader or the
/// converter deals with such text.
inline bool knownDeckTextGap(const std::string& deck) {
  if (keepKnown()) return false;
  for (const char ch : deck) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\n' && c != '\t') || c >= 0x7f) return true;
  }
  return false;
}

/// A finding that is not a crash by itself (a converted file that does not read back): say
/// why on stderr and abort, so that libFuzzer saves the input.
[[noreturn]] inline void finding(const std::string& why) {
  std::fprintf(stderr, "fuzz finding: %s\n", why.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace whirl::fuzz
