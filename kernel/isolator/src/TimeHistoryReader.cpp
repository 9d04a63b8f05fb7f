#include "whirl/isolator/TimeHistoryReader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "whirl/core/Error.hpp"

namespace whirl::isolator {

namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line + ",") {
    if (c == ',' || c == ';' || c == ' ' || c == '\t' || c == '\r') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  return out;
}

bool number(const std::string& s, double& v) {
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && errno != ERANGE && !s.empty();
}

TimeHistory parseTable(const std::string& text, const std::string& name, double factor, const std::string& first,
                       const std::string& second) {
  const std::string cols = "(" + first + ", " + second + ")";
  const std::string var = first.substr(0, first.find(' '));
  TimeHistory h;
  h.source = name;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++lineno;
    const auto pos = line.find_first_not_of(" \t\r");
    if (pos == std::string::npos || line[pos] == '#') continue;
    const auto f = fields(line);
    double t = 0.0, a = 0.0;
    const bool ok = f.size() >= 2 && number(f[0], t) && number(f[1], a);
    if (!ok) {
      if (h.time.empty() && !header_seen) {
        header_seen = true;  // one header line before the data
        continue;
      }
      throw InputError(name + ":" + std::to_string(lineno) + ": expected two numbers " + cols + ", got '" + line + "'");
    }
    if (f.size() > 2)
      throw InputError(name + ":" + std::to_string(lineno) + ": expected two columns " + cols + ", got " +
                       std::to_string(f.size()));
    if (!std::isfinite(t) || !std::isfinite(a))
      throw InputError(name + ":" + std::to_string(lineno) + ": values must be finite");
    if (!h.time.empty() && !(t > h.time.back())) {
      std::ostringstream os;
      os.precision(12);
      os << name << ":" << lineno << ": " << var << " must increase strictly: " << t << " follows " << h.time.back()
         << " (column " << first << ")";
      throw InputError(os.str());
    }
    h.time.push_back(t);
    h.accel.push_back(a * factor);
  }
  if (h.time.size() < 2)
    throw InputError(name + ": a table " + cols + " needs at least two rows; " + std::to_string(h.time.size()) + " found");
  return h;
}

}  // namespace

TimeHistory parseTimeHistory(const std::string& text, const std::string& name, double factor) {
  return parseTable(text, name, factor, "time [s]", "acceleration");
}

TimeHistory readTimeHistory(const std::string& path, double factor) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open time-history file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseTimeHistory(ss.str(), path, factor);
}

TimeHistory readTwoColumnTable(const std::string& path, const std::string& first, const std::string& second) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open table file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseTable(ss.str(), path, 1.0, first, second);
}

}  // namespace whirl::isolator
