#include "whirl/core/NumberText.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace whirl {

namespace {

/// Non-finite values as C's printf writes them.
bool special(std::string& out, double v) {
  if (std::isnan(v)) out += std::signbit(v) ? "-nan" : "nan";
  else if (std::isinf(v)) out += v < 0 ? "-inf" : "inf";
  else return false;
  return true;
}

void append(std::string& out, double v, std::chars_format f, int precision) {
  if (special(out, v)) return;
  std::array<char, 400> buf{};  // fixed(1e308, d) needs 309 digits before the point
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, f, precision);
  out.append(buf.data(), r.ptr);
}

}  // namespace

void appendExact(std::string& out, double v) { append(out, v, std::chars_format::general, 17); }

void appendSignificant(std::string& out, double v, int digits) {
  append(out, v, std::chars_format::general, digits < 1 ? 1 : digits);
}

void appendShortest(std::string& out, double v) {
  if (special(out, v)) return;
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);  // shortest round trip, shorter form
  out.append(buf.data(), r.ptr);
}

std::string shortest(double v) {
  std::string s;
  appendShortest(s, v);
  return s;
}

std::string exact(double v) {
  std::string s;
  appendExact(s, v);
  return s;
}

std::string significant(double v, int digits) {
  std::string s;
  appendSignificant(s, v, digits);
  return s;
}

std::string fixed(double v, int decimals) {
  std::string s;
  append(s, v, std::chars_format::fixed, decimals < 0 ? 0 : decimals);
  return s;
}

std::string roundTrip(double v) {
  std::string s;
  for (int p = 15; p < 17; ++p) {
    s.clear();
    appendSignificant(s, v, p);
    double back = 0.0;
    std::from_chars(s.data(), s.data() + s.size(), back);
    if (back == v) return s;
  }
  return exact(v);
}

}  // namespace whirl
