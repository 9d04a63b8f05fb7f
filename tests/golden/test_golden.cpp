// The golden outputs (tests/golden/README.md): every case of cases.txt is run again with the
// whirl executable of this build and every file it writes is compared with the recorded one:
// numbers to 1e-12 relative (with an absolute floor of 1e-12 times the largest magnitude of the
// same CSV column or JSON array, for values at the rounding level of their neighbours), text
// exactly. Wall-clock times are masked ("12.34 ms", keys and columns that hold seconds).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kRelative = 1e-12;

struct Case {
  std::string name, args;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<Case> readCases() {
  std::vector<Case> out;
  std::ifstream in(std::string(WHIRL_SOURCE_DIR) + "/tests/golden/cases.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto colon = line.find(": ");
    if (colon == std::string::npos) continue;
    out.push_back({line.substr(0, colon), line.substr(colon + 2)});
  }
  return out;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

bool isFigure(const fs::path& p) {
  const auto e = p.extension().string();
  return e == ".svg" || e == ".png" || e == ".pdf";
}

std::set<std::string> filesUnder(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && !isFigure(e.path())) out.insert(fs::relative(e.path(), dir).string());
  return out;
}

bool closeEnough(double a, double b, double scale) {
  if (a == b) return true;
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  return std::fabs(a - b) <= kRelative * std::max({std::fabs(a), std::fabs(b), scale});
}

/// A token of text: a number (with its value) or anything else.
struct Token {
  bool numeric = false;
  double value = 0.0;
  std::string text;
};

std::vector<Token> tokens(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char* begin = s.c_str() + i;
    char* end = nullptr;
    const bool starts = std::isdigit(static_cast<unsigned char>(s[i])) ||
                        ((s[i] == '-' || s[i] == '+' || s[i] == '.') && i + 1 < s.size() &&
                         (std::isdigit(static_cast<unsigned char>(s[i + 1])) || s[i + 1] == '.'));
    const bool after_word = i > 0 && (std::isalpha(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '_');
    if (starts && !after_word) {
      const double v = std::strtod(begin, &end);
      if (end != begin) {
        const std::size_t n = std::size_t(end - begin);
        out.push_back({true, v, s.substr(i, n)});
        i += n;
        continue;
      }
    }
    if (out.empty() || out.back().numeric) out.push_back({false, 0.0, ""});
    out.back().text += s[i++];
  }
  return out;
}

/// Wall-clock times in printed text: "12.34 ms" (and "saved 3.1 ms") become "<t> ms".
std::string maskTimes(const std::string& s) {
  std::string out;
  const auto t = tokens(s);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const bool timing = t[k].numeric && k + 1 < t.size() && t[k + 1].text.rfind(" ms", 0) == 0;
    out += timing ? "<t>" : t[k].text;
  }
  return out;
}

/// Markdown tables (whirl compare): cells of a column headed "run time" become "<t>".
std::string maskMarkdownTimes(const std::string& s) {
  std::istringstream in(s);
  std::string line, out;
  int column = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '|') {
      column = -1;
    } else {
      std::vector<std::string> cells;
      std::string cur;
      for (char ch : line.substr(1)) {
        if (ch == '|') cells.push_back(cur), cur.clear();
        else cur += ch;
      }
      for (std::size_t k = 0; k < cells.size(); ++k)
        if (cells[k].find("run time") != std::string::npos) column = int(k);
      if (column >= 0 && std::size_t(column) < cells.size() && cells[std::size_t(column)].find("run time") == std::string::npos &&
          cells[std::size_t(column)].find("---") == std::string::npos) {
        cells[std::size_t(column)] = " <t> ";
        line = "|";
        for (const auto& c : cells) line += c + "|";
      }
    }
    out += line + "\n";
  }
  return out;
}

/// Text compared token by token: numbers to tolerance, the rest exactly. Returns "" or a message.
std::string compareText(const std::string& want, const std::string& got, double scale = 0.0) {
  const auto a = tokens(maskTimes(maskMarkdownTimes(want))), b = tokens(maskTimes(maskMarkdownTimes(got)));
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const bool same = a[k].numeric && b[k].numeric ? closeEnough(a[k].value, b[k].value, scale) : a[k].text == b[k].text;
    if (!same) {
      std::string ctx;
      for (std::size_t j = k >= 3 ? k - 3 : 0; j < std::min(a.size(), k + 3); ++j) ctx += a[j].text;
      return "differs at '" + a[k].text + "' (now '" + b[k].text + "') in: ..." + ctx + "...";
    }
  }
  if (a.size() != b.size()) return "has " + std::to_string(b.size()) + " tokens, recorded " + std::to_string(a.size());
  return "";
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += c, ++i;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

bool parseNumber(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return *end == '\0';
}

bool timeColumn(const std::string& header) {
  return header.find("run time") != std::string::npos || header.find("seconds") != std::string::npos;
}

std::string compareCsv(const std::string& want, const std::string& got) {
  const auto a = lines(want), b = lines(got);
  if (a.size() != b.size()) return "has " + std::to_string(b.size()) + " lines, recorded " + std::to_string(a.size());
  if (a.empty()) return "";
  if (a[0] != b[0]) return "header '" + b[0] + "', recorded '" + a[0] + "'";
  const auto header = csvFields(a[0]);
  std::vector<double> scale(header.size(), 0.0);
  for (std::size_t r = 1; r < a.size(); ++r) {
    const auto f = csvFields(a[r]);
    for (std::size_t c = 0; c < f.size() && c < scale.size(); ++c) {
      double v = 0.0;
      if (parseNumber(f[c], v) && std::isfinite(v)) scale[c] = std::max(scale[c], std::fabs(v));
    }
  }
  for (std::size_t r = 1; r < a.size(); ++r) {
    const auto fa = csvFields(a[r]), fb = csvFields(b[r]);
    if (fa.size() != fb.size()) return "line " + std::to_string(r + 1) + " has another number of fields";
    for (std::size_t c = 0; c < fa.size(); ++c) {
      if (c < header.size() && timeColumn(header[c])) continue;
      double va = 0.0, vb = 0.0;
      const bool na = parseNumber(fa[c], va), nb = parseNumber(fb[c], vb);
      const bool same = na && nb ? closeEnough(va, vb, c < scale.size() ? scale[c] : 0.0)
                                 : compareText(fa[c], fb[c]).empty();
      if (!same)
        return "line " + std::to_string(r + 1) + " column '" + (c < header.size() ? header[c] : "?") + "': '" + fb[c] +
               "', recorded '" + fa[c] + "'";
    }
  }
  return "";
}

double arrayScale(const json& a) {
  double s = 0.0;
  for (const auto& v : a)
    if (v.is_number()) s = std::max(s, std::fabs(v.get<double>()));
  return s;
}

std::string compareJson(const json& a, const json& b, const std::string& path, double scale) {
  if (a.is_number() && b.is_number()) {
    return closeEnough(a.get<double>(), b.get<double>(), scale) ? "" : path + ": " + b.dump() + ", recorded " + a.dump();
  }
  if (a.type() != b.type()) return path + ": " + b.dump() + ", recorded " + a.dump();
  if (a.is_string()) {
    const std::string m = compareText(a.get<std::string>(), b.get<std::string>());
    return m.empty() ? "" : path + ": " + m;
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return path + ": " + std::to_string(b.size()) + " entries, recorded " + std::to_string(a.size());
    const double s = arrayScale(a);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string m = compareJson(a[i], b[i], path + "[" + std::to_string(i) + "]", s);
      if (!m.empty()) return m;
    }
    return "";
  }
  if (a.is_object()) {
    if (a.contains("columns") && a.contains("rows") && b.contains("rows") && a["rows"].size() == b["rows"].size()) {
      // a result table: wall-clock columns ("run time") are masked
      json a2 = a, b2 = b;
      for (std::size_t c = 0; c < a["columns"].size(); ++c) {
        if (a["columns"][c].value("name", "").find("run time") == std::string::npos) continue;
        for (std::size_t r = 0; r < a["rows"].size(); ++r) {
          if (c < a2["rows"][r].size()) a2["rows"][r][c] = 0;
          if (c < b2["rows"][r].size()) b2["rows"][r][c] = 0;
        }
      }
      a2.erase("columns");
      b2.erase("columns");
      if (a["columns"] != b["columns"]) return path + ".columns: " + b["columns"].dump() + ", recorded " + a["columns"].dump();
      return compareJson(a2, b2, path, scale);
    }
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (it.key().find("seconds") != std::string::npos) continue;
      if (!b.contains(it.key())) return path + "." + it.key() + " is missing";
      const std::string m = compareJson(it.value(), b.at(it.key()), path + "." + it.key(), 0.0);
      if (!m.empty()) return m;
    }
    for (auto it = b.begin(); it != b.end(); ++it)
      if (!a.contains(it.key())) return path + "." + it.key() + " is new";
    return "";
  }
  return a == b ? "" : path + ": " + b.dump() + ", recorded " + a.dump();
}

class Golden : public ::testing::TestWithParam<Case> {};

TEST_P(Golden, OutputsAgreeWithTheRecordedOnes) {
  const Case& c = GetParam();
  const fs::path golden = fs::path(WHIRL_SOURCE_DIR) / "tests/golden" / c.name;
  ASSERT_TRUE(fs::is_directory(golden)) << "no recorded outputs for " << c.name << " (tests/golden/record.sh)";
  const fs::path out = fs::temp_directory_path() / ("whirl-golden-" + std::to_string(::getpid())) / c.name;
  fs::remove_all(out);
  fs::create_directories(out);
  std::string args = c.args;
  replaceAll(args, "{out}", out.string());
  const std::string cmd = "cd '" + std::string(WHIRL_SOURCE_DIR) + "' && '" + std::string(WHIRL_EXE) + "' " + args +
                          " > '" + (out / "stdout.txt").string() + "' 2> '" + (out.parent_path() / (c.name + ".err")).string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << readFile(out.parent_path() / (c.name + ".err"));
  const std::string build = fs::canonical(fs::path(WHIRL_EXE).parent_path() / "..").string();
  const auto want = filesUnder(golden), got = filesUnder(out);
  for (const auto& f : want) EXPECT_TRUE(got.count(f)) << c.name << ": " << f << " is no longer written";
  for (const auto& f : got) EXPECT_TRUE(want.count(f)) << c.name << ": " << f << " is new (record it on purpose)";
  for (const auto& f : want) {
    if (!got.count(f)) continue;
    const std::string recorded = readFile(golden / f);
    std::string now = readFile(out / f);
    replaceAll(now, out.string(), "{out}");
    replaceAll(now, build, "{build}");
    std::string message;
    const std::string ext = fs::path(f).extension().string();
    if (ext == ".csv") message = compareCsv(recorded, now);
    else if (ext == ".json") message = compareJson(json::parse(recorded), json::parse(now), "", 0.0);
    else message = compareText(recorded, now);
    EXPECT_EQ(message, "") << c.name << "/" << f;
  }
  fs::remove_all(out);
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Cases, Golden, ::testing::ValuesIn(readCases()), caseName);

}  // namespace
