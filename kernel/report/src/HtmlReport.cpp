#include "whirl/report/HtmlReport.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>

#include "whirl/report/ResultsReader.hpp"
#include "whirl/report/RotorDrawing.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/Files.hpp"
#include "whirl/analysis/FigureTools.hpp"
#include "whirl/isolator/IsolatedMassSystem.hpp"

namespace whirl::report {

namespace {

constexpr std::size_t kMaxRows = 200;  // longer tables: the first rows, and the CSV for all

std::string base64(const std::string& bytes) {
  using namespace boost::archive::iterators;
  using It = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  std::string out(It(bytes.begin()), It(bytes.end()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string cellText(const Cell& c) {
  if (auto d = std::get_if<double>(&c)) {
    if (!std::isfinite(*d)) return "";
    std::ostringstream os;
    os.precision(7);
    os << *d;
    return os.str();
  }
  return text(c);
}

void keyValueTable(std::ostream& o, const std::map<std::string, std::string>& m, const std::string& k,
                   const std::string& v) {
  o << "<table><thead><tr><th>" << k << "</th><th>" << v << "</th></tr></thead><tbody>\n";
  for (const auto& [a, b] : m) o << "<tr><td>" << escapeXml(a) << "</td><td>" << escapeXml(b) << "</td></tr>\n";
  if (m.empty()) o << "<tr><td colspan='2'>(none)</td></tr>\n";
  o << "</tbody></table>\n";
}

void rotorSummary(std::ostream& o, const RotorModel& m, const Units& u) {
  const auto z = m.stationPositions();
  o << "<figure>" << rotorSvg(m, u) << "<figcaption>The rotor: shaft segments (blue), disks and rigid bodies "
    << "(grey), bearings (orange), rigid supports (grey, hatched), station numbers below.</figcaption></figure>\n"
    << "<p>" << m.stationCount() << " stations, " << m.segments.size() << " segments, length "
    << u.fromSI(Quantity::Length, z.back()) << " " << u.label(Quantity::Length) << ", total mass "
    << u.fromSI(Quantity::Mass, m.totalMass()) << " " << u.label(Quantity::Mass) << ", " << m.bodies.size()
    << " rigid bodies, " << m.bearings.size() << " bearings.</p>\n";
  o << "<table><thead><tr><th>bearing</th><th>station</th><th>model and parameters</th></tr></thead><tbody>\n";
  for (const auto& b : m.bearings) {
    std::string p = b.model;
    for (const auto& [k, v] : b.params) p += " " + k + "=" + v.text;
    o << "<tr><td>" << escapeXml(b.name) << "</td><td>" << b.station + 1 << "</td><td>" << escapeXml(p)
      << "</td></tr>\n";
  }
  o << "</tbody></table>\n";
  if (!m.bodies.empty()) {
    o << "<table><thead><tr><th>rigid body</th><th>station</th><th>mass [" << u.label(Quantity::Mass)
      << "]</th></tr></thead><tbody>\n";
    for (const auto& b : m.bodies)
      o << "<tr><td>" << escapeXml(b.name) << "</td><td>" << b.station + 1 << "</td><td>"
        << u.fromSI(Quantity::Mass, b.mass) << "</td></tr>\n";
    o << "</tbody></table>\n";
  }
}

void resultTable(std::ostream& o, const Table& t) {
  o << "<section class='table' id='table-" << escapeXml(t.name) << "'><h3>" << escapeXml(t.title) << "</h3>\n"
    << "<p class='file'>" << escapeXml(t.name) << ".csv: " << t.rows.size() << " rows";
  if (t.rows.size() > kMaxRows) o << " (the first " << kMaxRows << " shown; all in the CSV file)";
  o << "</p>\n<div class='scroll'><table><thead><tr>";
  for (const auto& c : t.columns) o << "<th>" << escapeXml(axisLabel(c)) << "</th>";
  o << "</tr></thead><tbody>\n";
  for (std::size_t r = 0; r < t.rows.size() && r < kMaxRows; ++r) {
    o << "<tr>";
    for (const auto& c : t.rows[r]) o << "<td>" << escapeXml(cellText(c)) << "</td>";
    o << "</tr>\n";
  }
  o << "</tbody></table></div></section>\n";
}

const char* kStyle =
    "body{font-family:sans-serif;max-width:1100px;margin:1em auto;padding:0 1em;color:#222}"
    "h1{font-size:1.6em}h2{border-bottom:2px solid #3182bd;padding-bottom:.2em;margin-top:1.6em}"
    "h3{font-size:1.05em;margin-bottom:.2em}table{border-collapse:collapse;font-size:.85em;margin:.4em 0}"
    "th,td{border:1px solid #ccc;padding:2px 6px;text-align:right}th{background:#eef3f8}"
    "td:first-child,th:first-child{text-align:left}.scroll{max-height:420px;overflow:auto}"
    "figure{margin:1em 0}figure img{width:100%;max-width:900px;border:1px solid #ddd}"
    "figcaption{font-size:.9em;color:#444}.file{font-size:.85em;color:#666;margin:0}"
    ".note{background:#fff4e5;border-left:4px solid #e6550d;padding:.4em .8em}nav a{margin-right:1em}";

}  // namespace

const std::vector<std::string>& reportSections() {
  static const std::vector<std::string> s = {"model", "run", "warnings", "figures", "tables"};
  return s;
}

void writeHtmlReport(const Results& r, const FigureRun& figures, const std::string& path) {
  std::ostringstream o;
  const auto info = [&](const std::string& k) {
    const auto it = r.info.find(k);
    return it == r.info.end() ? std::string() : it->second;
  };
  const Units out = runUnits(r, figures.model.get());  // with the model's gravity
  o << "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
    << "<meta name='viewport' content='width=device-width, initial-scale=1'>"
    << "<title>Whirl report: " << escapeXml(info("model")) << "</title><style>" << kStyle << "</style></head><body>\n"
    << "<h1>Whirl report: " << escapeXml(info("model")) << "</h1>\n<p>whirl " << escapeXml(info("whirl_version"))
    << "; model file " << escapeXml(info("model_file")) << "; study "
    << escapeXml(info("study_file").empty() ? "(defaults)" : info("study_file")) << "; results in '"
    << escapeXml(info("output_units")) << "' units.</p>\n<nav>";
  for (const auto& s : reportSections()) o << "<a href='#" << s << "'>" << s << "</a>";
  o << "</nav>\n";
  for (const auto& n : figures.notes) o << "<p class='note'>" << escapeXml(n) << "</p>\n";

  o << "<section id='model'><h2>Model</h2>\n";
  if (figures.model) rotorSummary(o, *figures.model, out);
  else if (const auto iso = r.tablesOf(tables::isolators::spec()); !iso.empty())
    o << "<figure>" << isolatorLayoutSvg(*iso.front()) << "<figcaption>Isolator positions relative to the centre of gravity."
      << "</figcaption></figure>\n";
  keyValueTable(o, r.info, "item", "value");
  o << "</section>\n";

  o << "<section id='run'><h2>Run: versions, plugins, settings</h2>\n<h3>Plugins (role: key, parameters, file)</h3>\n";
  keyValueTable(o, r.plugins, "role", "plugin");
  o << "<h3>Study settings</h3>\n";
  keyValueTable(o, r.settings, "key", "value");
  o << "</section>\n";

  o << "<section id='warnings'><h2>Warnings</h2>\n";
  if (r.warnings.empty()) o << "<p>None.</p>\n";
  else {
    o << "<ul>";
    for (const auto& w : r.warnings) o << "<li>" << escapeXml(w) << "</li>";
    o << "</ul>\n";
  }
  o << "</section>\n";

  o << "<section id='figures'><h2>Figures</h2>\n";
  if (figures.figures.empty()) o << "<p>No figures" << (figures.gnuplot_missing ? " (gnuplot is missing)." : ".")
                                 << "</p>\n";
  for (const auto& f : figures.figures) {
    o << "<figure id='figure-" << escapeXml(f.figure.name) << "'><h3>" << escapeXml(f.figure.title) << "</h3><img alt='"
      << escapeXml(f.figure.title) << "' src='data:image/svg+xml;base64," << base64(slurp(f.files.front()))
      << "'><figcaption>" << escapeXml(f.figure.caption) << " (figures/" << escapeXml(f.figure.name)
      << ".svg, .png)</figcaption></figure>\n";
  }
  o << "</section>\n";

  o << "<section id='tables'><h2>Tables</h2>\n";
  for (const auto& t : r.tables) resultTable(o, t);
  o << "</section>\n</body></html>\n";

  writeFileAtomically(path, o.str());
}

}  // namespace whirl::report
