#include "whirl/report/Gnuplot.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "whirl/core/Error.hpp"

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
  std::ofstream os(path);
  if (!os) throw InputError(path + ": cannot write");
  os.precision(17);
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    const Series& se = f.series[s];
    os << "# series " << s << ": " << se.title << "\n";
    for (std::size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) {
      if (std::isfinite(se.x[i]) && std::isfinite(se.y[i])) {
        os << se.x[i] << " " << se.y[i];
        if (i < se.z.size()) os << " " << se.z[i];
        os << "\n";
      }
      else os << "\n";  // a gap in the line
    }
    os << "\n\n";
  }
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
  if (f.logx) g << "set logscale x\nset format x '10^{%L}'\n";
  if (f.logy) g << "set logscale y\nset format y '10^{%L}'\n";
  if (f.equal_axes) g << "set size ratio -1\n";
  for (const auto& c : f.commands) g << c << "\n";
  std::ostringstream plot;
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    plot << (s ? ", \\\n     " : "plot ") << quoted(data_file) << " index " << s << (f.series[s].z.empty() ? " using 1:2 with " : " using 1:2:3 with ")
         << f.series[s].style << " title " << quoted(plain(f.series[s].title));
  }
  if (f.series.empty()) plot << "plot NaN notitle";
  const std::string stem = fs::path(data_file).stem().string();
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
  fs::create_directories(dir);
  const fs::path base = fs::path(dir) / f.name;
  for (const std::string ext : {".svg", ".png", ".pdf"}) fs::remove(base.string() + ext);  // no stale images
  writeData(f, base.string() + ".dat");
  {
    std::ofstream gp(base.string() + ".gp");
    if (!gp) throw InputError(base.string() + ".gp: cannot write");
    gp << gnuplotScript(f, f.name + ".dat", o);
  }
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
