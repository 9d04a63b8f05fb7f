#include "whirl/report/RotorDrawing.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "whirl/report/ResultsReader.hpp"
#include "whirl/analysis/FigureTools.hpp"
#include "whirl/isolator/IsolatedMassSystem.hpp"

namespace whirl::report {

std::string escapeXml(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

namespace {

/// The drawing's frame: model length to x, diameters to height (exaggerated, sy >= sx, for
/// legibility), around the axis line at y = axis.
struct Frame {
  double left, sx, sy, axis;
  double X(double z) const { return left + z * sx; }
};

/// Each segment: its outline (with its title), the mass diameter if larger, the bore.
void drawSegments(const RotorModel& m, const Units& u, const std::vector<double>& z, const Frame& f,
                  std::ostream& o) {
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    const Segment& s = m.segments[k];
    const double h = std::max(s.outer_diameter * f.sy, 1.5), hi = s.inner_diameter * f.sy;
    const double hm = s.mass_outer_diameter * f.sy;
    o << "<rect x='" << f.X(z[k]) << "' y='" << f.axis - h / 2 << "' width='" << s.length * f.sx << "' height='" << h
      << "' fill='#9ecae1' stroke='#3182bd' stroke-width='1'><title>segment " << k + 1 << ": length "
      << u.fromSI(Quantity::Length, s.length) << " " << u.label(Quantity::Length) << ", D "
      << u.fromSI(Quantity::Length, s.outer_diameter) << " " << u.label(Quantity::Length) << "</title></rect>\n";
    if (hm > h + 0.5)
      o << "<rect x='" << f.X(z[k]) << "' y='" << f.axis - hm / 2 << "' width='" << s.length * f.sx << "' height='"
        << hm << "' fill='none' stroke='#3182bd' stroke-dasharray='3 2'/>\n";
    if (hi > 0.5)
      o << "<rect x='" << f.X(z[k]) << "' y='" << f.axis - hi / 2 << "' width='" << s.length * f.sx << "' height='"
        << hi << "' fill='#ffffff' stroke='#6baed6' stroke-width='0.6'/>\n";
  }
}

/// Each rigid body: a bar at its CG, its height growing with its mass, and its name.
void drawBodies(const RotorModel& m, const Units& u, const std::vector<double>& z, const Frame& f, std::ostream& o) {
  double mass_max = 0.0;
  for (const auto& b : m.bodies) mass_max = std::max(mass_max, b.mass);
  for (const auto& b : m.bodies) {
    const double h = 90.0 + 60.0 * (mass_max > 0 ? b.mass / mass_max : 0.0), w = 10.0;
    const double x = f.X(z[std::size_t(b.station)]) + b.cg_offset * f.sx;
    o << "<rect x='" << x - w / 2 << "' y='" << f.axis - h / 2 << "' width='" << w << "' height='" << h
      << "' fill='#636363' stroke='#252525'><title>" << escapeXml(b.name) << ": mass "
      << u.fromSI(Quantity::Mass, b.mass) << " " << u.label(Quantity::Mass) << "</title></rect>\n"
      << "<text x='" << x << "' y='" << f.axis - h / 2 - 6 << "' text-anchor='middle'>" << escapeXml(b.name)
      << "</text>\n";
  }
}

/// Half the height of the shaft drawing at a station (the larger of the adjoining segments).
double halfHeightAt(const RotorModel& m, const Frame& f, int st) {
  double h = 0.0;
  for (int k : {st - 1, st})
    if (k >= 0 && k < int(m.segments.size()))
      h = std::max({h, m.segments[std::size_t(k)].outer_diameter, m.segments[std::size_t(k)].mass_outer_diameter});
  return std::max(h * f.sy / 2, 1.0);
}

/// Each bearing (a triangle under the shaft, named with its model) and each deflection
/// constraint (a grey triangle on hatched ground).
void drawSupports(const RotorModel& m, const std::vector<double>& z, const Frame& f, std::ostream& o) {
  for (const auto& b : m.bearings) {
    const double top = f.axis + halfHeightAt(m, f, b.station) + 1, x = f.X(z[std::size_t(b.station)]), y = top + 30;
    o << "<path d='M" << x << "," << top << " L" << x - 12 << "," << y << " L" << x + 12 << "," << y
      << " Z' fill='#fdae6b' stroke='#e6550d' stroke-width='1.5'><title>bearing " << escapeXml(b.name) << ": "
      << escapeXml(b.model) << "</title></path>\n"
      << "<line x1='" << x - 16 << "' y1='" << y + 3 << "' x2='" << x + 16 << "' y2='" << y + 3
      << "' stroke='#e6550d' stroke-width='2'/>\n"
      << "<text x='" << x << "' y='" << y + 17 << "' text-anchor='middle' fill='#a63603'>" << escapeXml(b.name)
      << " (" << escapeXml(b.model) << ")</text>\n";
  }
  for (const auto& k : m.constraints) {
    if (!k.deflection) continue;
    const double top = f.axis + halfHeightAt(m, f, k.station) + 1, x = f.X(z[std::size_t(k.station)]), y = top + 30;
    o << "<path d='M" << x << "," << top << " L" << x - 12 << "," << y << " L" << x + 12 << "," << y
      << " Z' fill='#d9d9d9' stroke='#525252' stroke-width='1.5'><title>rigid support at station " << k.station + 1
      << (k.slope ? " (clamped)" : "") << "</title></path>\n";
    for (int h = -16; h <= 12; h += 7)
      o << "<line x1='" << x + h << "' y1='" << y + 10 << "' x2='" << x + h + 6 << "' y2='" << y
        << "' stroke='#525252'/>\n";
  }
}

/// A tick at every station, numbered (at most about 40 numbers, always the last).
void drawStations(const std::vector<double>& z, const Frame& f, std::ostream& o) {
  for (std::size_t k = 0; k < z.size(); ++k) {
    const bool label = z.size() <= 40 || k % std::size_t(std::ceil(double(z.size()) / 40.0)) == 0 || k + 1 == z.size();
    o << "<line x1='" << f.X(z[k]) << "' y1='" << f.axis + 100 << "' x2='" << f.X(z[k]) << "' y2='" << f.axis + 107
      << "' stroke='#555'/>\n";
    if (label)
      o << "<text x='" << f.X(z[k]) << "' y='" << f.axis + 119 << "' text-anchor='middle' fill='#555' font-size='9'>"
        << k + 1 << "</text>\n";
  }
}

}  // namespace

std::string rotorSvg(const RotorModel& m, const Units& u) {
  const auto z = m.stationPositions();
  const double length = std::max(z.back(), 1e-12);
  double dmax = 0.0;
  for (const auto& s : m.segments) dmax = std::max({dmax, s.outer_diameter, s.mass_outer_diameter});
  if (dmax <= 0.0) dmax = length / 20.0;
  const double W = 960, left = 50, right = 40, width = W - left - right;
  const Frame f{left, width / length, 70.0 / dmax, 130};
  std::ostringstream o;
  o.precision(5);
  o << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 " << W << " 300' width='100%' role='img' "
    << "aria-label='rotor drawing' font-family='sans-serif' font-size='11'>\n"
    << "<line x1='" << left - 20 << "' y1='" << f.axis << "' x2='" << W - 10 << "' y2='" << f.axis
    << "' stroke='#888' stroke-dasharray='8 3 2 3'/>\n";
  drawSegments(m, u, z, f, o);
  drawBodies(m, u, z, f, o);
  drawSupports(m, z, f, o);
  drawStations(z, f, o);
  o << "<text x='" << left << "' y='" << f.axis + 140 << "' fill='#555'>stations 1.." << z.size() << "; length "
    << u.fromSI(Quantity::Length, length) << " " << u.label(Quantity::Length)
    << "; diameters drawn at " << std::setprecision(3) << f.sy / f.sx << " times the length scale</text>\n";
  o << "</svg>\n";
  return o.str();
}

std::string isolatorLayoutSvg(const Table& t) {
  using namespace tables::isolators;
  const int n = t.column(Isolator), x = t.column(X), y = t.column(Y), zc = t.column(Z);
  if (n < 0 || x < 0 || y < 0 || zc < 0 || t.rows.empty()) return "";
  double r = 1e-12;
  for (const auto& row : t.rows)
    for (int c : {x, y, zc}) r = std::max(r, std::fabs(number(row[std::size_t(c)])));
  const double half = 130, s = 0.85 * half / r;
  std::ostringstream o;
  o.precision(5);
  o << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 620 320' width='70%' role='img' "
    << "aria-label='isolator layout' font-family='sans-serif' font-size='11'>\n";
  const std::string unit = t.columns[std::size_t(x)].unit;
  const std::pair<int, int> views[2] = {{x, y}, {x, zc}};
  const char* names[2] = {"plan view (x right, y up)", "side view (x right, z up)"};
  for (int v = 0; v < 2; ++v) {
    const double cx = 155 + 310 * v, cy = 160;
    o << "<rect x='" << cx - half << "' y='" << cy - half << "' width='" << 2 * half << "' height='" << 2 * half
      << "' fill='#fafafa' stroke='#ccc'/>\n"
      << "<text x='" << cx << "' y='" << cy + half + 16 << "' text-anchor='middle'>" << names[v] << ", " << unit
      << "</text>\n"
      << "<path d='M" << cx - 8 << "," << cy << " H" << cx + 8 << " M" << cx << "," << cy - 8 << " V" << cy + 8
      << "' stroke='black' stroke-width='2'/><text x='" << cx + 10 << "' y='" << cy - 6 << "'>CG</text>\n";
    for (const auto& row : t.rows) {
      const double px = cx + s * number(row[std::size_t(views[v].first)]);
      const double py = cy - s * number(row[std::size_t(views[v].second)]);
      o << "<circle cx='" << px << "' cy='" << py << "' r='6' fill='#fdae6b' stroke='#e6550d'/><text x='" << px + 8
        << "' y='" << py + 4 << "'>" << escapeXml(text(row[std::size_t(n)])) << "</text>\n";
    }
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace whirl::report
