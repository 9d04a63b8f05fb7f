#include "whirl/report/Gnuplot.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/Files.hpp"

namespace whirl::report {

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) {  // gnuplot string: single quotes, '' inside
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// gnuplot's enhanced text treats ^ _ @ & { } as markup; labels here are plain.
std::string plain(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '^' || c == '_' || c == '@' || c == '&' || c == '{' || c == '}' || c == '~') out += '\\';
    out += c;
  }
  return out;
}

void writeData(const Figure& f, const std::string& path) {
  std::ostringstream os;
  os.precision(17);
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    const Series& se = f.series[s];
    os << "# series " << s << ": " << se.title << "\n";
    // a run of non-finite points is one gap: one blank line (two would end the block for
    // gnuplot's `index`, and every later series would be read from the wrong block)
    bool points = false, gap = false;
    for (std::size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) {
      if (!std::isfinite(se.x[i]) || !std::isfinite(se.y[i])) {
        gap = points;
        continue;
      }
      if (gap) os << "\n";
      gap = false;
      points = true;
      os << se.x[i] << " " << se.y[i];
      if (i < se.z.size()) os << " " << se.z[i];
      os << "\n";
    }
    os << "\n\n";
  }
  writeFileAtomically(path, os.str());
}

/// The gnuplot functions of the tick blocks (tickBlock).
const char* const kTickFunctions =
    "# Ticks (whirl): a dry run on the 'unknown' terminal sets every axis range as gnuplot\n"
    "# autoscales it; then the ticks are 1, 2 or 5 x 10^n apart (4 to 10 of them, as gnuplot\n"
    "# chooses) and their labels carry enough significant digits to tell every tick apart on\n"
    "# any range. A linear range narrower than 1e-6 of its values (a constant with round-off)\n"
    "# is widened to +-1 %, as gnuplot widens an empty range.\n"
    "whirl_step(span) = (whirl_p = 10.0**floor(log10(span) + 1e-9), whirl_n = span / whirl_p, \\\n"
    "  (whirl_n < 2 ? 0.2 : whirl_n < 5 ? 0.5 : 1.0) * whirl_p)\n"
    "whirl_max(lo, hi) = abs(lo) > abs(hi) ? abs(lo) : abs(hi)\n"
    "# digits: from the largest value down to the step's decade, and every digit left of the point\n"
    "whirl_digits(lo, hi, step) = (whirl_e = floor(log10(whirl_max(lo, hi)) + 1e-9), \\\n"
    "  whirl_s = whirl_e - floor(log10(step) + 1e-9) + 1, \\\n"
    "  whirl_e >= 0 && whirl_e < 6 && whirl_s < whirl_e + 1 ? whirl_e + 1 : whirl_s < 1 ? 1 : whirl_s)\n"
    "whirl_format(lo, hi, step) = sprintf('%%.%dh', whirl_digits(lo, hi, step))\n"
    "# log axes: is v in the range; is m one of 1, 2, 5\n"
    "whirl_in(v) = v >= whirl_lo * (1 - 1e-9) && v <= whirl_hi * (1 + 1e-9)\n"
    "whirl_125(m) = m == 1 || m == 2 || m == 5\n";

/// True if the figure's own commands place the ticks or set the tick format of `axis` (an
/// explicit tick list, `unset <axis>tics`, `set format <axis>`): the renderer leaves it alone.
bool ownTicks(const Figure& f, const std::string& axis) {
  for (const auto& c : f.commands) {
    std::istringstream in(c);
    std::string verb, what, arg;
    in >> verb >> what >> arg;
    if (verb == "unset" && what == axis + "tics") return true;
    if (verb == "set" && what == "format" && arg == axis) return true;
    if (verb == "set" && what == axis + "tics" && (arg.rfind("(", 0) == 0 || arg == "add")) return true;
  }
  return false;
}

/// gnuplot commands that set the ticks and tick format of `axis` ("x", "y", "cb") from the
/// range of the dry run (GPVAL_<AXIS>_MIN/MAX).
std::string tickBlock(const std::string& axis, bool log) {
  std::string upper;
  for (char c : axis) upper += char(std::toupper(static_cast<unsigned char>(c)));
  const std::string tics = "set " + axis + "tics", format = "set format " + axis;
  std::ostringstream g;
  g << "# " << axis << " axis\n"
    << "whirl_lo = GPVAL_" << upper << "_MIN; whirl_hi = GPVAL_" << upper << "_MAX\n";
  if (!log) {
    g << "whirl_c = (whirl_lo + whirl_hi) / 2.0\n"
      << "if (whirl_c != 0 && whirl_hi - whirl_lo <= 1e-6 * whirl_max(whirl_lo, whirl_hi)) {\n"
      << "  whirl_st = whirl_step(0.02 * abs(whirl_c))\n"
      << "  whirl_lo = whirl_st * floor((whirl_c - 0.01 * abs(whirl_c)) / whirl_st)\n"
      << "  whirl_hi = whirl_st * ceil((whirl_c + 0.01 * abs(whirl_c)) / whirl_st)\n"
      << "} else {\n"
      << "  whirl_st = whirl_step(whirl_hi - whirl_lo)\n"
      << "}\n"
      << "set " << axis << "range [whirl_lo:whirl_hi]\n"
      << tics << " whirl_st\n"
      << format << " whirl_format(whirl_lo, whirl_hi, whirl_st)\n";
    return g.str();
  }
  // log axis: powers of ten (labelled 10^n) when the range holds three or more of them; else
  // 1, 2, 5 x 10^n (or every 1..9 x 10^n, or a linear step) so that three or more ticks show
  g << "set " << axis << "range [whirl_lo:whirl_hi]\n"
    << "whirl_d0 = int(floor(log10(whirl_lo) + 1e-9)); whirl_d1 = int(floor(log10(whirl_hi) + 1e-9))\n"
    << "whirl_powers = 0; whirl_n125 = 0; whirl_n19 = 0\n"
    << "do for [whirl_d = whirl_d0 : whirl_d1] {\n"
    << "  do for [whirl_m = 1 : 9] {\n"
    << "    if (whirl_in(whirl_m * 10.0**whirl_d)) {\n"
    << "      whirl_n19 = whirl_n19 + 1; whirl_n125 = whirl_n125 + whirl_125(whirl_m); whirl_powers = whirl_powers + (whirl_m == 1)\n"
    << "    }\n"
    << "  }\n"
    << "}\n"
    << "if (whirl_powers >= 3) {\n"
    << "  " << format << " '10^{%L}'\n"
    << "} else {\n"
    << "  if (whirl_n19 >= 3) {\n"
    << "    " << tics << " ()\n"
    << "    do for [whirl_d = whirl_d0 : whirl_d1] {\n"
    << "      do for [whirl_m = 1 : 9] {\n"
    << "        whirl_v = whirl_m * 10.0**whirl_d\n"
    << "        if (whirl_in(whirl_v) && (whirl_n125 < 3 || whirl_125(whirl_m))) { " << tics << " add (whirl_v) }\n"
    << "      }\n"
    << "    }\n"
    << "    " << format << " whirl_format(whirl_lo, whirl_hi, 10.0**whirl_d0)\n"
    << "  } else {\n"
    << "    whirl_st = whirl_step(whirl_hi - whirl_lo)\n"
    << "    " << tics << " ()\n"
    << "    do for [whirl_k = int(ceil(whirl_lo / whirl_st - 1e-9)) : int(floor(whirl_hi / whirl_st + 1e-9))] {\n"
    << "      " << tics << " add (whirl_k * whirl_st)\n"
    << "    }\n"
    << "    " << format << " whirl_format(whirl_lo, whirl_hi, whirl_st)\n"
    << "  }\n"
    << "}\n";
  return g.str();
}

}  // namespace


namespace {

bool executable(const fs::path& p) { return fs::is_regular_file(p) && access(p.c_str(), X_OK) == 0; }

}  // namespace

std::string findGnuplot(const GnuplotOptions& o) {
  const std::string how = "; install it (Debian package gnuplot-nox, scripts/bootstrap.sh) or give its path with "
                          "--gnuplot PATH. The CSV and JSON results are written regardless.";
  if (o.executable.empty()) throw GnuplotMissing("figures need gnuplot, and no gnuplot path is set" + how);
  if (o.executable.find('/') != std::string::npos) {
    if (executable(o.executable)) return o.executable;
    throw GnuplotMissing("figures need gnuplot; '" + o.executable + "' is not an executable file" + how);
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string d;
  while (std::getline(dirs, d, ':'))
    if (!d.empty() && executable(fs::path(d) / o.executable)) return (fs::path(d) / o.executable).string();
  throw GnuplotMissing("figures need gnuplot; '" + o.executable + "' was not found on PATH (" +
                       std::string(path ? path : "unset") + ")" + how);
}

std::string gnuplotScript(const Figure& f, const std::string& data_file, const GnuplotOptions& o) {
  std::ostringstream g;
  g << "# " << f.title << " (written by whirl; data in " << data_file << ")\n"
    << "set encoding utf8\nset datafile missing '?'\n"
    << "set title " << quoted(plain(f.title)) << " font ',15'\n"
    << "set xlabel " << quoted(plain(f.xlabel)) << " font ',13'\nset ylabel " << quoted(plain(f.ylabel))
    << " font ',13'\n"
    << "set grid xtics ytics mxtics mytics lc rgb '#d0d0d0' lw 1, lc rgb '#ececec' lw 0.5\n"
    << "set border lw 1.2\nset key outside right top box opaque font ',11'\nset tics font ',11'\n"
    << "set mxtics\nset mytics\nset autoscale xfix\n"
    << "set linetype 1 lc rgb '#1f77b4'\nset linetype 2 lc rgb '#d62728'\nset linetype 3 lc rgb '#2ca02c'\n"
    << "set linetype 4 lc rgb '#9467bd'\nset linetype 5 lc rgb '#ff7f0e'\nset linetype 6 lc rgb '#8c564b'\n"
    << "set linetype 7 lc rgb '#e377c2'\nset linetype 8 lc rgb '#17becf'\nset linetype cycle 8\n";
  if (f.logx) g << "set logscale x\n";
  if (f.logy) g << "set logscale y\n";
  if (f.equal_axes) g << "set size ratio -1\n";
  for (const auto& c : f.commands) g << c << "\n";
  std::ostringstream plot;
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    plot << (s ? ", \\\n     " : "plot ") << quoted(data_file) << " index " << s << (f.series[s].z.empty() ? " using 1:2 with " : " using 1:2:3 with ")
         << f.series[s].style << " title " << quoted(plain(f.series[s].title));
  }
  if (f.series.empty()) plot << "plot NaN notitle";
  const std::string stem = fs::path(data_file).stem().string();
  if (!f.series.empty()) {
    const bool palette = std::any_of(f.series.begin(), f.series.end(), [](const Series& s) { return !s.z.empty(); });
    g << kTickFunctions << "set terminal unknown\n" << plot.str() << "\n"
      << (ownTicks(f, "x") ? "" : tickBlock("x", f.logx)) << (ownTicks(f, "y") ? "" : tickBlock("y", f.logy))
      << (palette && !ownTicks(f, "cb") ? tickBlock("cb", false) : "");
    plot.str("replot");
  }
  g << "set terminal svg size 900,560 dynamic enhanced font 'DejaVu Sans,12' background rgb 'white'\n"
    << "set output " << quoted(stem + ".svg") << "\n" << plot.str() << "\n";
  if (o.png)
    g << "set terminal pngcairo size 1200,750 enhanced font 'DejaVu Sans,12' background rgb 'white'\n"
      << "set output " << quoted(stem + ".png") << "\nreplot\n";
  if (o.pdf)
    g << "set terminal pdfcairo size 9in,5.6in enhanced font 'DejaVu Sans,10'\n"
      << "set output " << quoted(stem + ".pdf") << "\nreplot\n";
  g << "unset output\n";
  return g.str();
}

std::vector<std::string> renderFigure(const Figure& f, const std::string& dir, const GnuplotOptions& o) {
  const std::string exe = findGnuplot(o);
  createFolder(dir);
  const fs::path base = fs::path(dir) / f.name;
  for (const std::string ext : {".svg", ".png", ".pdf"}) fs::remove(base.string() + ext);  // no stale images
  writeData(f, base.string() + ".dat");
  writeFileAtomically(base.string() + ".gp", gnuplotScript(f, f.name + ".dat", o));
  const std::string log = base.string() + ".log";
  const std::string cmd = "cd " + shellQuoted(dir) + " && " + shellQuoted(exe) + " " + shellQuoted(f.name + ".gp") +
                          " > " + shellQuoted(f.name + ".log") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream lf(log);
  std::stringstream messages;
  messages << lf.rdbuf();
  if (rc != 0) throw NumericalError("figure '" + f.name + "': gnuplot failed (" + exe + "): " + messages.str());
  std::vector<std::string> made;
  for (const std::string ext : {".svg", ".png", ".pdf"}) {
    const fs::path p = base.string() + ext;
    if (fs::exists(p)) made.push_back(p.string());
  }
  if (made.empty() || fs::file_size(base.string() + ".svg") == 0)
    throw NumericalError("figure '" + f.name + "': gnuplot wrote no SVG: " + messages.str());
  fs::remove(log);
  return made;
}

}  // namespace whirl::report
