#pragma once
// Helpers of the figure and report tests: run a bundled model through `whirl run --report`
// (once per test program), read the CSV results and the .dat files gnuplot plotted, and
// check that a figure's data series are the result numbers.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace whirl_figures_test {

// The CSV files carry 17 significant digits and the .dat files too: the figure data must be
// the result numbers, not a rounded copy (1e-12 relative allows for the decimal round trip).
constexpr double kSame = 1e-12;

struct Result {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("whirl_figures_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

inline Result shell(const std::string& cmd) {
  const fs::path out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
  const int status = std::system((cmd + " >" + out.string() + " 2>" + err.string()).c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline std::string model(const std::string& name) { return std::string(WHIRL_SOURCE_DIR) + "/models/" + name + "/model.toml"; }

/// Runs a model file (with an optional study text) once per test program, with --report.
inline fs::path runFileWithReport(const std::string& model_file, const std::string& key, const std::string& study = "") {
  static std::map<std::string, fs::path> done;
  if (done.count(key)) return done[key];
  const fs::path dir = scratch() / key;
  std::string args = model_file + " -o " + dir.string() + " --report";
  if (!study.empty()) {
    const fs::path ini = scratch() / (key + ".ini");
    std::ofstream(ini) << study;
    args += " -c " + ini.string();
  }
  const Result r = shell(std::string(WHIRL_EXE) + " run " + args);
  EXPECT_EQ(r.code, 0) << r.err << r.out;
  return done[key] = dir;
}

/// Runs a bundled model (models/NAME/model.toml) once per test program, with --report.
inline fs::path runWithReport(const std::string& name, const std::string& key, const std::string& study = "") {
  return runFileWithReport(model(name), key, study);
}

inline std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool q = false;
  for (char c : line) {
    if (c == '"') q = !q;
    else if (c == ',' && !q) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

/// A CSV result file: header -> column index, and the cells.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& h) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == h) return int(i);
    ADD_FAILURE() << "no CSV column '" << h << "'";
    return 0;
  }
  double num(std::size_t r, const std::string& h) const { return std::stod(rows[r][std::size_t(col(h))]); }
  std::string text(std::size_t r, const std::string& h) const { return rows[r][std::size_t(col(h))]; }
};

inline Csv readCsv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  EXPECT_TRUE(in) << p;
  std::string line;
  std::getline(in, line);
  c.header = fields(line);
  while (std::getline(in, line))
    if (!line.empty()) c.rows.push_back(fields(line));
  return c;
}

/// The series gnuplot plotted: one (x, y) list per "# series" block of NAME.dat.
struct Block {
  std::string title;
  std::vector<double> x, y, z;  ///< z: a third column, if any
};
inline std::vector<Block> readDat(const fs::path& p) {
  std::vector<Block> out;
  std::ifstream in(p);
  EXPECT_TRUE(in) << "missing " << p;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# series", 0) == 0) {
      out.push_back({line.substr(line.find(':') + 2), {}, {}, {}});
    } else if (!line.empty() && !out.empty()) {
      std::istringstream ss(line);
      double x, y, z;
      ss >> x >> y;
      out.back().x.push_back(x);
      out.back().y.push_back(y);
      if (ss >> z) out.back().z.push_back(z);
    }
  }
  return out;
}

inline void expectNear(double got, double want, const std::string& what) {
  EXPECT_NEAR(got, want, kSame * std::max(1.0, std::fabs(want))) << what;
}

/// The block's points are exactly (x, y) of the CSV rows selected by `keep`, in order.
template <class Keep>
inline void expectBlockIsCsv(const Block& b, const Csv& c, const std::string& x, const std::string& y, Keep keep,
                      double (*transform)(double) = nullptr) {
  std::size_t k = 0;
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    if (!keep(r)) continue;
    ASSERT_LT(k, b.x.size()) << "block '" << b.title << "' has fewer points than the CSV rows";
    expectNear(b.x[k], c.num(r, x), b.title + " x, row " + std::to_string(r + 2));
    const double want = transform ? transform(c.num(r, y)) : c.num(r, y);
    expectNear(b.y[k], want, b.title + " y, row " + std::to_string(r + 2));
    ++k;
  }
  EXPECT_EQ(k, b.x.size()) << "block '" << b.title << "'";
  EXPECT_GT(k, 0u) << "block '" << b.title << "' matched no CSV row";
}

inline const auto every = [](std::size_t) { return true; };

/// SVG: an XML document with an <svg> root, plot paths and the axis labels; PNG: signature.
inline void expectImages(const fs::path& dir, const std::string& name, const std::vector<std::string>& labels) {
  const std::string svg = slurp(dir / "figures" / (name + ".svg"));
  ASSERT_FALSE(svg.empty()) << name << ".svg missing or empty";
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("<path"), std::string::npos) << name << ": no plotted path";
  for (const auto& l : labels) EXPECT_NE(svg.find(l), std::string::npos) << name << ".svg lacks '" << l << "'";
  const std::string png = slurp(dir / "figures" / (name + ".png"));
  ASSERT_GT(png.size(), 1000u) << name << ".png";
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

inline double absolute(double v) { return std::fabs(v); }

/// A tick label of an SVG gnuplot drew: its text (tspans joined, "×10" + superscript as
/// "×10^n") and its number.
struct TickLabel {
  std::string text;
  double value;
  double x, y;  ///< where it is drawn (SVG pixels)
};

/// The number a tick label shows ("0.0109", "-2"; "1.5×10" or "10" with a superscript
/// exponent "-5"), or NaN.
inline double tickValue(const std::vector<std::string>& parts) {
  auto parse = [](const std::string& s, double& v) {
    const auto b = s.find_first_not_of(' ');
    if (b == std::string::npos) return false;
    char* end = nullptr;
    v = std::strtod(s.c_str() + b, &end);
    return end != s.c_str() + b && *end == '\0';
  };
  double v = NAN, e = 0.0;
  if (parts.empty()) return NAN;
  std::string m = parts[0];
  if (parts.size() >= 2 && parse(parts[1], e) && m.size() >= 2 && m.compare(m.size() - 2, 2, "10") == 0) {
    m.erase(m.size() - 2);
    const std::string times = "\xc3\x97";  // "×"
    if (m.size() >= times.size() && m.compare(m.size() - times.size(), times.size(), times) == 0) m.erase(m.size() - times.size());
    if (m.find_first_not_of(' ') == std::string::npos) m = "1";
    return parse(m, v) ? v * std::pow(10.0, e) : NAN;
  }
  return parse(m, v) ? v : NAN;
}

/// The tick labels of one axis of a gnuplot SVG: 'x' (below the plot), 'y' (left), 'c' (the
/// colour box, right). Numeric labels only (legend entries are not numbers), grouped by the
/// line they are drawn on; the largest group is the axis.
inline std::vector<TickLabel> tickLabels(const std::string& svg, char axis) {
  static const std::regex group(
      "<g transform=\"translate\\(([-0-9.]+),([-0-9.]+)\\)( rotate\\([^)]*\\))?\"[^>]*text-anchor=\"(\\w+)\">\\s*<text>(.*?)</text>");
  static const std::regex tspan("<tspan[^>]*>([^<]*)</tspan>");
  std::map<std::string, std::vector<TickLabel>> lines;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), group); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    const std::string anchor = m[4], rotated = m[3];
    const bool want = axis == 'y' ? anchor == "end" && rotated.empty()
                    : axis == 'c' ? anchor == "start" && rotated.empty()
                                  : anchor == "middle" || !rotated.empty();
    if (!want) continue;
    const std::string body = m[5];
    std::vector<std::string> parts;
    for (auto t = std::sregex_iterator(body.begin(), body.end(), tspan); t != std::sregex_iterator(); ++t)
      parts.push_back((*t)[1]);
    const double v = tickValue(parts);
    if (!std::isfinite(v)) continue;
    std::string text;
    for (std::size_t i = 0; i < parts.size(); ++i) text += (i == 1 ? "^" : "") + parts[i];
    const double x = std::stod(m[1]), y = std::stod(m[2]);
    lines[axis == 'x' ? std::string(m[2]) : std::string(m[1])].push_back({text, v, x, y});
  }
  std::vector<TickLabel> best;
  for (auto& [at, labels] : lines)
    if (labels.size() > best.size()) best = labels;
  return best;
}

/// Every label of the axis is a different text, the labels show increasing numbers along the
/// axis (left to right, bottom to top), and there are at least `least` of them.
inline void expectDistinctTicks(const std::string& svg, char axis, const std::string& what, std::size_t least = 3) {
  auto labels = tickLabels(svg, axis);
  std::string all;
  for (const auto& l : labels) all += " '" + l.text + "'";
  EXPECT_GE(labels.size(), least) << what << " " << axis << " axis:" << all;
  std::sort(labels.begin(), labels.end(), [&](const TickLabel& a, const TickLabel& b) {
    return axis == 'x' ? a.x < b.x : a.y > b.y;
  });
  for (std::size_t i = 1; i < labels.size(); ++i) {
    EXPECT_NE(labels[i].text, labels[i - 1].text) << what << " " << axis << " axis repeats a label:" << all;
    EXPECT_GT(labels[i].value, labels[i - 1].value) << what << " " << axis << " axis:" << all;
  }
}

}  // namespace whirl_figures_test
