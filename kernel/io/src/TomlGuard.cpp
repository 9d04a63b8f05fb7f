#include "TomlGuard.hpp"

#include <cstdint>

#include "whirl/core/Error.hpp"

namespace whirl::io {

namespace {

constexpr const char* kBackslashEscape =
    "a backslash before a non-ASCII character in a string (valid escapes: \\b \\t \\n \\f \\r \\\" \\\\ "
    "\\uXXXX \\UXXXXXXXX)";

/// Length of the well-formed UTF-8 sequence at text[i] (1..4), or 0 if it is malformed.
std::size_t utf8Length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return k < text.size() ? std::uint8_t(text[k]) : std::uint8_t(0); };
  const std::uint8_t b0 = byte(i);
  if (b0 < 0x80) return 1;
  const auto cont = [&](std::size_t k) { return (byte(k) & 0xC0) == 0x80; };
  if (b0 >= 0xC2 && b0 <= 0xDF) return cont(i + 1) ? 2 : 0;
  if (b0 >= 0xE0 && b0 <= 0xEF) {
    const std::uint8_t b1 = byte(i + 1);
    if (b0 == 0xE0 && b1 < 0xA0) return 0;   // overlong
    if (b0 == 0xED && b1 >= 0xA0) return 0;  // UTF-16 surrogate
    return cont(i + 1) && cont(i + 2) ? 3 : 0;
  }
  if (b0 >= 0xF0 && b0 <= 0xF4) {
    const std::uint8_t b1 = byte(i + 1);
    if (b0 == 0xF0 && b1 < 0x90) return 0;  // overlong
    if (b0 == 0xF4 && b1 >= 0x90) return 0;  // above U+10FFFF
    return cont(i + 1) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  }
  return 0;
}

class Guard {
 public:
  Guard(const std::string& text, const std::string& name) : t_(text), name_(name) {}

  void run() {
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (std::uint8_t(c) >= 0x80) fail("a non-ASCII character outside a string or comment");
      if (c == '#') {
        comment();
      } else if (c == '"' || c == '\'') {
        // a string starts a key or a value, so it follows one of these (or a new line); a quote
        // glued to other text ("a = 1'") is no string, and toml++ misreads what follows it
        if (last_ != '\n' && last_ != '=' && last_ != '[' && last_ != ',' && last_ != '{' && last_ != '.')
          fail(std::string("a quote after '") + last_ + "' (a string must start a key or a value)");
        if (t_.compare(i_, 3, std::string(3, c)) == 0) multiLine(c);
        else singleLine(c);
        last_ = c;
      } else if (c == '\n') {
        newline();
      } else {
        if (c == '[' && line_start_ && open_.empty()) header();
        // one key = value per line outside inline tables: a second '=' is inside a bare value
        // ("a = 1u-='x..."), where toml++ misreads what follows
        if (c == '=' && open_.empty()) {
          if (equals_) fail("a second '=' on the line (a value cannot contain '=' outside a string)");
          equals_ = true;
        }
        if (c == '[' || c == '{') {
          // a bracket opens a header, an array or an inline table, so it follows one of these;
          // glued to other text ("a = 14['''") it is inside a bare value toml++ misreads
          if (last_ != '\n' && last_ != '=' && last_ != '[' && last_ != ',')
            fail(std::string("a '") + c + "' after '" + last_ + "' (an array or inline table must start a value)");
          open_.push_back(c);
        }
        if ((c == ']' || c == '}') && !open_.empty()) {
          // a closer of the other kind ("[}", "[1, }", "{]"): toml++ assumes it never starts a value
          if ((c == '}') != (open_.back() == '{'))
            fail(std::string("a '") + c + "' closes a '" + open_.back() + "'");
          open_.pop_back();
        }
        if ((c == 'T' || c == 't') && dateBefore() && !(i_ + 1 < t_.size() && t_[i_ + 1] >= '0' && t_[i_ + 1] <= '9'))
          fail("a date-time whose time does not start with a digit after the 'T' (valid: 1979-05-27T07:32:00)");
        // a date, a blank and a digit: toml++ reads a date-time and asserts the time is whole
        if (c == ' ' && dateBefore() && i_ + 1 < t_.size() && digit(t_[i_ + 1]) &&
            !(i_ + 5 < t_.size() && digit(t_[i_ + 2]) && t_[i_ + 3] == ':' && digit(t_[i_ + 4]) && digit(t_[i_ + 5])))
          fail("a date followed by a blank and a digit that is not a time (valid: 1979-05-27 07:32:00)");
        if (c == '-' && datePrefix() && !dateAfter())
          fail("a value that starts like a date but is not one (valid: YYYY-MM-DD, e.g. 1979-05-27)");
        if (c != ' ' && c != '\t' && c != '\r') {
          line_start_ = false;
          last_ = c;
        }
        ++i_;
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line_) + ": " + what);
  }
  /// A table header at i_: '[' or '[[', blanks, then a key must start (a bare-key character or
  /// a quote); toml++ 3.3.0's parse_key assumes so and misbehaves otherwise ("[[[", "[{", "[=").
  void header() const {
    if (t_.compare(i_, 3, "[[[") == 0) fail("a table header opens with '[[[' (valid: [table] or [[array-of-tables]])");
    std::size_t k = i_ + (t_.compare(i_, 2, "[[") == 0 ? 2 : 1);
    while (k < t_.size() && (t_[k] == ' ' || t_[k] == '\t')) ++k;
    const char first = k < t_.size() ? t_[k] : '\n';
    const bool key = (first >= 'A' && first <= 'Z') || (first >= 'a' && first <= 'z') || (first >= '0' && first <= '9') ||
                     first == '_' || first == '-' || first == '"' || first == '\'';
    if (!key)
      fail("a table header must start with a key (letters, digits, '_', '-' or a quoted key), not " +
           (first == '\n' || first == '\r' ? std::string("the end of the line") : "'" + std::string(1, first) + "'"));
  }
  static bool digit(char d) { return d >= '0' && d <= '9'; }
  /// True if the '-' at i_ follows exactly four digits that begin a value (after '=', '[' or ','
  /// and blanks): the start of a date.
  bool datePrefix() const {
    if (i_ < 4) return false;
    for (std::size_t k = 1; k <= 4; ++k)
      if (!digit(t_[i_ - k])) return false;
    std::size_t k = i_ - 4;
    while (k > 0 && (t_[k - 1] == ' ' || t_[k - 1] == '\t')) --k;
    return k > 0 && (t_[k - 1] == '=' || t_[k - 1] == '[' || t_[k - 1] == ',');
  }
  /// True if "-MM-DD" follows at i_.
  bool dateAfter() const {
    return i_ + 5 < t_.size() && digit(t_[i_ + 1]) && digit(t_[i_ + 2]) && t_[i_ + 3] == '-' && digit(t_[i_ + 4]) &&
           digit(t_[i_ + 5]);
  }
  /// True if the 10 characters before i_ are a date YYYY-MM-DD.
  bool dateBefore() const {
    if (i_ < 10) return false;
    for (std::size_t k = 0; k < 10; ++k) {
      const char d = t_[i_ - 10 + k];
      const bool dash = k == 4 || k == 7;
      if (dash ? d != '-' : !(d >= '0' && d <= '9')) return false;
    }
    return true;
  }
  void newline() {
    last_ = '\n';
    if (open_.empty()) equals_ = false;
    ++line_;
    ++i_;
    line_start_ = true;
  }
  /// Advances over one character of string or comment content, checking its UTF-8.
  void content() {
    if (t_[i_] == '\n') {
      newline();
      return;
    }
    const std::size_t n = utf8Length(t_, i_);
    if (n == 0) fail("malformed UTF-8 (byte 0x" + hex(std::uint8_t(t_[i_])) + ")");
    i_ += n;
  }
  static std::string hex(std::uint8_t b) {
    const char* d = "0123456789ABCDEF";
    return {d[b >> 4], d[b & 15]};
  }
  void comment() {
    while (i_ < t_.size() && t_[i_] != '\n') content();
  }
  void singleLine(char quote) {
    ++i_;
    while (i_ < t_.size() && t_[i_] != quote && t_[i_] != '\n') {
      if (quote == '"' && t_[i_] == '\\' && i_ + 1 < t_.size() && std::uint8_t(t_[i_ + 1]) >= 0x80)
        fail(kBackslashEscape);
      if (quote == '"' && t_[i_] == '\\' && i_ + 1 < t_.size() && t_[i_ + 1] != '\n') i_ += 1;  // escaped char
      content();
    }
    if (!(i_ < t_.size() && t_[i_] == quote)) fail("a string that does not end on its line");
    ++i_;
    line_start_ = false;
  }
  void multiLine(char quote) {
    const std::string close(3, quote);
    i_ += 3;
    while (i_ < t_.size() && t_.compare(i_, 3, close) != 0) {
      if (quote == '"' && t_[i_] == '\\') {
        // a line-ending backslash: toml++ skips the whitespace that follows, testing each
        // character, so the first one after it must be ASCII
        std::size_t k = i_ + 1;
        while (k < t_.size() && (t_[k] == ' ' || t_[k] == '\t' || t_[k] == '\r')) ++k;
        // an escape of a non-ASCII character is invalid, and toml++ tests it for whitespace
        if (k < t_.size() && std::uint8_t(t_[k]) >= 0x80)
          fail(kBackslashEscape);
        if (k < t_.size() && t_[k] == '\n') {
          while (k < t_.size() && (t_[k] == ' ' || t_[k] == '\t' || t_[k] == '\r' || t_[k] == '\n')) {
            if (t_[k] == '\n') ++line_;
            ++k;
          }
          if (k < t_.size() && std::uint8_t(t_[k]) >= 0x80)
            fail("a non-ASCII character right after a line-ending backslash in a multi-line string "
                 "(toml++ 3.3.0 cannot read it; start the line with an ASCII character)");
          i_ = k;
          continue;
        }
        if (i_ + 1 < t_.size() && t_[i_ + 1] != '\n') ++i_;  // escaped char
      }
      content();
    }
    if (i_ >= t_.size()) fail("a multi-line string that does not end");
    i_ = std::min(t_.size(), i_ + 3);
    // up to two more quotes may close the string ("""a"""")
    while (i_ < t_.size() && t_[i_] == quote) ++i_;
    line_start_ = false;
  }

  const std::string& t_;
  const std::string& name_;
  std::size_t i_ = 0;
  long line_ = 1;
  std::string open_;  // open [ and { (an array or inline table may span lines)
  char last_ = '\n';  // the last character outside strings and comments that is not blank
  bool equals_ = false;  // the line's key = value '=' was seen (outside brackets)
  bool line_start_ = true;
};

}  // namespace

void guardTomlText(const std::string& text, const std::string& name) { Guard(text, name).run(); }

}  // namespace whirl::io
