#include "whirl/io/deck/CardFields.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "whirl/core/Error.hpp"

namespace whirl::deck {

namespace {

[[noreturn]] void bad(const CardPlace& at, const FieldSpec& f, const std::string& text, const std::string& why,
                      const std::string& valid) {
  throw InputError(describe(at, f) + ": '" + text + "' " + why + "; valid: " + valid);
}

std::string validForm(const FieldSpec& f) {
  if (f.kind == FieldKind::Integer)
    return "a right-justified integer in columns " + std::to_string(f.first) + "-" + std::to_string(f.last()) +
           " (" + f.format() + ", blank = 0)";
  return "a number in columns " + std::to_string(f.first) + "-" + std::to_string(f.last()) + " (" + f.format() +
         ": digits with an optional sign, decimal point and exponent E+nn, D+nn or +nn; without a point " +
         (f.decimals ? "the last " + std::to_string(f.decimals) + " digits are decimals" : "it is an integer") +
         "; blank = 0)";
}

bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

}  // namespace

std::string FieldSpec::format() const {
  if (kind == FieldKind::Integer) return "I" + std::to_string(width);
  return (decimals == 0 && width == 10 ? "F" : "E") + std::to_string(width) + "." + std::to_string(decimals);
}

std::string describe(const CardPlace& at, const FieldSpec& f) {
  return at.file + ":" + std::to_string(at.line) + ": " + at.card + ", columns " + std::to_string(f.first) + "-" +
         std::to_string(f.last()) + " (" + f.name + (f.meaning.empty() ? "" : ", " + f.meaning) + ")";
}

std::string fieldText(const std::string& line, const FieldSpec& f) {
  std::string out;
  for (int c = f.first; c <= f.last(); ++c) {
    const std::size_t i = std::size_t(c - 1);
    out += i < line.size() ? line[i] : ' ';
  }
  return out;
}

long readInteger(const std::string& line, const FieldSpec& f, const CardPlace& at) {
  const std::string raw = fieldText(line, f);
  for (char c : raw)
    if (c == '\t') bad(at, f, raw, "contains a tab (cards have fixed columns)", validForm(f));
  const auto b = raw.find_first_not_of(' ');
  if (b == std::string::npos) return 0;
  const auto e = raw.find_last_not_of(' ');
  const std::string t = raw.substr(b, e - b + 1);
  std::size_t i = (t[0] == '+' || t[0] == '-') ? 1 : 0;
  if (i == t.size()) bad(at, f, raw, "is a sign without digits", validForm(f));
  for (std::size_t k = i; k < t.size(); ++k)
    if (!isDigit(t[k])) {
      if (t[k] == ' ') bad(at, f, raw, "has blanks between its digits (the report's FORTRAN reads them as zeros)", validForm(f));
      bad(at, f, raw, "is not an integer", validForm(f));
    }
  if (e + 1 < raw.size())
    bad(at, f, raw,
        "is not right-justified (the report's FORTRAN reads trailing blanks as zeros: '" + t + "' would be " + t +
            std::string(raw.size() - e - 1, '0') + ")",
        validForm(f));
  return std::strtol(t.c_str(), nullptr, 10);
}

double readReal(const std::string& line, const FieldSpec& f, const CardPlace& at) {
  const std::string raw = fieldText(line, f);
  for (char c : raw)
    if (c == '\t') bad(at, f, raw, "contains a tab (cards have fixed columns)", validForm(f));
  const auto b = raw.find_first_not_of(' ');
  if (b == std::string::npos) return 0.0;
  const auto e = raw.find_last_not_of(' ');
  const std::string t = raw.substr(b, e - b + 1);
  std::size_t i = 0;
  std::string mant;
  if (t[i] == '+' || t[i] == '-') mant += t[i++];
  int digits = 0;
  bool point = false;
  while (i < t.size() && (isDigit(t[i]) || (t[i] == '.' && !point))) {
    if (t[i] == '.') point = true;
    else ++digits;
    mant += t[i++];
  }
  if (digits == 0) bad(at, f, raw, "has no digits before its exponent", validForm(f));
  long exponent = 0;
  bool has_exponent = false;
  if (i < t.size()) {
    const char c = char(std::toupper(static_cast<unsigned char>(t[i])));
    if (c == 'E' || c == 'D') ++i;
    else if (c != '+' && c != '-') {
      if (c == ' ') bad(at, f, raw, "has blanks inside the number (the report's FORTRAN reads them as zeros)", validForm(f));
      bad(at, f, raw, "is not a number", validForm(f));
    }
    std::string ex;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ex += t[i++];
    int exdigits = 0;
    while (i < t.size() && isDigit(t[i])) {
      ex += t[i++];
      ++exdigits;
    }
    if (exdigits == 0 || i != t.size())
      bad(at, f, raw, t.find(' ') != std::string::npos ? "has blanks inside the number (the report's FORTRAN reads them as zeros)"
                                                        : "has a malformed exponent",
          validForm(f));
    exponent = std::strtol(ex.c_str(), nullptr, 10);
    has_exponent = true;
  }
  if (e + 1 < raw.size() && (!point || has_exponent))
    bad(at, f, raw,
        std::string("is not right-justified (the report's FORTRAN reads trailing blanks as zeros, here in the ") +
            (has_exponent ? "exponent" : "integer part") + ")",
        validForm(f));
  if (!point) exponent -= f.decimals;
  const std::string number = mant + "e" + std::to_string(exponent);
  const double v = std::strtod(number.c_str(), nullptr);
  if (!std::isfinite(v)) bad(at, f, raw, "is out of the range of a double", validForm(f));
  return v;
}

std::string formatInteger(long value, const FieldSpec& f, const std::string& what) {
  const std::string s = std::to_string(value);
  if (int(s.size()) > f.width)
    throw InputError(what + " = " + s + " does not fit the " + std::to_string(f.width) + " columns of " + f.name +
                     " (" + f.format() + ")");
  return std::string(std::size_t(f.width) - s.size(), ' ') + s;
}

namespace {

/// Exponent form with p significant digits: "1.5282E+05" (mantissa always has a point).
std::string exponentForm(double value, int p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*E", p - 1, value);
  std::string s = buf;
  const auto ex = s.find('E');
  std::string mant = s.substr(0, ex), expo = s.substr(ex + 2);
  if (mant.find('.') == std::string::npos) mant += ".0";
  while (expo.size() > 2 && expo[0] == '0') expo.erase(0, 1);
  return mant + "E" + s[ex + 1] + expo;
}

std::string fixedForm(double value, int decimals) {
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  if (decimals == 0) s += ".";
  return s;
}

double readBack(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

}  // namespace

std::string formatReal(double value, const FieldSpec& f, const std::string& what) {
  if (!std::isfinite(value)) throw InputError(what + " is not a finite number");
  const double tol = 1e-13 * std::fabs(value);
  std::string best;  // the closest form that fits, if none is exact
  double best_error = INFINITY;
  auto consider = [&](const std::string& s) {
    if (int(s.size()) > f.width) return false;
    const double err = std::fabs(readBack(s) - value);
    if (err < best_error || (err <= tol && best_error <= tol)) {
      best = s;
      best_error = err;
    }
    return err <= tol;
  };
  // the shortest exact form: fixed first in F fields ("160000.0"), exponent first in E fields
  // ("1.5282E+05", as the report writes them); zero is "0.0"
  bool exact = value == 0.0 && consider("0.0");
  auto fixed = [&] {
    for (int k = 1; k <= 9 && !exact; ++k) exact = consider(fixedForm(value, k));
  };
  auto exponent = [&] {
    for (int p = 1; p <= 17 && !exact; ++p) exact = consider(exponentForm(value, p));
  };
  if (f.decimals == 0) {
    fixed();
    exponent();
  } else {
    exponent();
    fixed();
  }
  if (best.empty())
    throw InputError(what + " = " + exponentForm(value, 6) + " does not fit the " + std::to_string(f.width) +
                     " columns of " + f.name + " (" + f.format() + ")");
  return std::string(std::size_t(f.width) - best.size(), ' ') + best;
}

void CardImage::put(const FieldSpec& f, const std::string& text) { putText(f.first, f.width, text); }

void CardImage::putText(int first, int width, const std::string& text) {
  const std::size_t end = std::size_t(first - 1 + width);
  if (line_.size() < end) line_.resize(end, ' ');
  for (std::size_t i = 0; i < std::size_t(width) && i < text.size(); ++i) line_[std::size_t(first - 1) + i] = text[i];
}

std::string CardImage::str() const {
  const auto e = line_.find_last_not_of(' ');
  return e == std::string::npos ? std::string() : line_.substr(0, e + 1);
}

FieldSpec integerField(int index, const std::string& name, const std::string& meaning) {
  return FieldSpec{1 + 5 * index, 5, FieldKind::Integer, 0, name, meaning};
}

FieldSpec realField(int first, int width, int decimals, const std::string& name, const std::string& meaning) {
  return FieldSpec{first, width, FieldKind::Real, decimals, name, meaning};
}

}  // namespace whirl::deck
