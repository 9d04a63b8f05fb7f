#include "whirl/io/deck/ReportLayout.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "ReportLayoutImpl.hpp"
#include "whirl/rotor/analyses/DampedTables.hpp"
#include "whirl/rotor/analyses/ImpedanceTables.hpp"
#include "whirl/rotor/analyses/ModalTables.hpp"
#include "whirl/rotor/analyses/TorsionTables.hpp"
#include "whirl/search/Grid.hpp"

namespace whirl::deck::detail {

/// A number as the report's printouts show it (FORTRAN E12.4: "  0.5920E+04").
std::string e12(double v) {
  if (v == 0.0) return "  0.0000E+00";
  char buf[32];
  int ex = int(std::floor(std::log10(std::fabs(v)))) + 1;
  double m = v / std::pow(10.0, ex);
  if (std::fabs(m) >= 0.99995) {
    m /= 10.0;
    ++ex;
  }
  std::snprintf(buf, sizeof buf, "%s0.%04.0fE%+03d", m < 0 ? " -" : "  ", std::fabs(m) * 1e4, ex);
  return buf;
}

/// An output item's heading: its number and title.
void item(std::ostream& os, const std::string& number_text, const std::string& title) {
  os << "\n" << std::left << std::setw(6) << number_text << std::right << " " << title << "\n";
}

namespace {

/// sign x 10^lg in the same style, without forming the (often overflowing) number itself.
std::string e12Log(double sign, double lg) {
  if (sign == 0.0) return "  0.0000E+00";
  long ex = long(std::floor(lg)) + 1;
  double m = std::pow(10.0, lg - double(ex));
  if (m >= 0.99995) {
    m /= 10.0;
    ++ex;
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "%s0.%04.0fE%+03ld", sign < 0 ? " -" : "  ", m * 1e4, ex);
  return buf;
}

std::string cellText(const Cell& c) {
  if (const double* d = std::get_if<double>(&c)) return e12(*d);
  if (const long* l = std::get_if<long>(&c)) return std::to_string(*l);
  return std::get<std::string>(c);
}

double number(const Cell& c) {
  if (const double* d = std::get_if<double>(&c)) return *d;
  if (const long* l = std::get_if<long>(&c)) return double(*l);
  return NAN;
}

/// The speed group (1-based) an instance label g<N>[f<M>] names; 0 for none.
int labelGroup(const std::string& table_name) {
  const auto at = table_name.find('@');
  if (at == std::string::npos || at + 2 > table_name.size() || table_name[at + 1] != 'g') return 0;
  int n = 0;
  std::size_t i = at + 2;
  for (; i < table_name.size() && std::isdigit(static_cast<unsigned char>(table_name[i])); ++i) n = 10 * n + (table_name[i] - '0');
  return i == at + 2 ? 0 : n;
}

/// The tables of `spec` that hold speed group `gi`'s rows: those of the part that computed the
/// group, and of an asynchronous group only those of its own analysis instance (instances of
/// asynchronous groups are never merged, so their label names the group).
std::vector<const ResultTable*> tables(const Runs& runs, const TableSpecPtr& spec, std::size_t gi, bool asynchronous) {
  std::vector<const ResultTable*> out;
  const std::size_t part = gi < runs.part_of_group.size() ? runs.part_of_group[gi] : 0;
  if (part >= runs.records.size()) return out;
  for (const ResultTable* t : runs.records[part].tablesOf(spec)) {
    const int g = labelGroup(t->name);
    if (asynchronous && g != 0 && g != int(gi + 1)) continue;
    out.push_back(t);
  }
  return out;
}

bool within(double v, double lo, double hi) {
  const double tol = 1e-9 * std::max(std::fabs(lo), std::fabs(hi)) + 1e-12;
  return v >= lo - tol && v <= hi + tol;
}

}  // namespace

/// The rows of speed group gi of the tables of `spec` (by their speed and frequency columns,
/// `speed` / `frequency` declared columns or -1).
void groupRows(std::ostream& os, const Runs& runs, const TableSpecPtr& spec, int speed, int frequency, int station,
               std::size_t gi, const SpeedGroup& g, const std::vector<Col>& cols, const std::string& empty,
               const std::vector<int>& only_stations) {
  bool header = false, any = false;
  for (const ResultTable* t : tables(runs, spec, gi, g.lrun == 0)) {
    const int sp = speed >= 0 ? t->column(speed) : -1, fr = frequency >= 0 ? t->column(frequency) : -1;
    std::vector<int> idx;
    for (const auto& c : cols) idx.push_back(t->column(c.column));
    if (!header) {
      for (const auto& c : cols) os << std::setw(16) << (c.name + (c.unit.empty() || c.unit == "-" ? "" : " (" + c.unit + ")"));
      os << "\n";
      header = true;
    }
    const int st = station >= 0 ? t->column(station) : -1;
    for (const auto& row : t->rows) {
      if (!only_stations.empty() && st >= 0 &&
          std::find(only_stations.begin(), only_stations.end(), int(number(row[std::size_t(st)]))) == only_stations.end())
        continue;
      const double s = sp >= 0 ? number(row[std::size_t(sp)]) : g.lo, f = fr >= 0 ? number(row[std::size_t(fr)]) : NAN;
      bool in = g.lrun == 1 ? within(s, g.lo, g.points == 1 ? g.lo : g.hi) : within(s, g.lo, g.lo);
      if (in && g.lrun == 0 && fr >= 0) {
        bool inf = false;
        for (const auto& fg : g.frequencies) inf = inf || within(f, fg.lo, fg.points == 1 ? fg.lo : fg.hi);
        in = inf;
      }
      if (!in) continue;
      any = true;
      for (int i : idx) os << std::setw(16) << (i >= 0 ? cellText(row[std::size_t(i)]) : std::string("-"));
      os << "\n";
    }
  }
  if (!any) os << "  " << empty << "\n";
}

namespace {

/// The determinant from the listing's sign and log10 |D| columns.
void determinants(std::ostream& os, const Runs& runs, std::size_t gi, const SpeedGroup& g) {
  os << std::setw(14) << "speed (rpm)" << std::setw(16) << "frequency (Hz)" << std::setw(18) << "co-rotational"
     << std::setw(18) << "counter-rot." << "\n";
  bool any = false;
  using namespace tables::level1_listing;
  for (const ResultTable* t : tables(runs, spec(), gi, g.lrun == 0)) {
    const int sp = t->column(Speed), fr = t->column(Frequency), s1 = t->column(DPlusSign), l1 = t->column(DPlusLog),
              s2 = t->column(DMinusSign), l2 = t->column(DMinusLog);
    for (const auto& row : t->rows) {
      const double s = number(row[std::size_t(sp)]), f = number(row[std::size_t(fr)]);
      bool in = g.lrun == 1 ? within(s, g.lo, g.points == 1 ? g.lo : g.hi) : within(s, g.lo, g.lo);
      if (g.lrun == 0) {
        bool inf = false;
        for (const auto& fg : g.frequencies) inf = inf || within(f, fg.lo, fg.points == 1 ? fg.lo : fg.hi);
        in = in && inf;
      }
      if (!in) continue;
      any = true;
      auto det = [&](int sc, int lc) { return e12Log(number(row[std::size_t(sc)]), number(row[std::size_t(lc)])); };
      os << std::setw(14) << std::fixed << std::setprecision(1) << s << std::setw(16) << std::setprecision(3) << f
         << std::defaultfloat << "    " << det(s1, l1) << "      " << det(s2, l2) << "\n";
    }
  }
  if (!any) os << "  (no listing rows for this group)\n";
}

void rotorItems(const Deck& d, const Runs& runs, std::ostream& os) {
  item(os, "1.0", d.title);
  os << "  IDENT " << d.ident << "\n  SHAFT SEGMENTS " << d.lseg << "    SHAFT MATERIALS " << d.lmat
     << "    LUMPED INERTIA STATIONS " << d.lmas << "    BEARINGS " << d.lbea << "\n";
  item(os, "2.0", "SHAFT DIMENSIONS");
  os << std::setw(8) << "ELEMENT" << std::setw(14) << "LENGTH (in)" << std::setw(14) << "I.D. (in)" << std::setw(14)
     << "O.D. (in)" << std::setw(14) << "M.I.D. (in)" << std::setw(14) << "M.O.D. (in)" << "\n";
  for (const auto& s : d.segments)
    os << std::setw(8) << s.index << "  " << e12(s.length) << "  " << e12(s.stiffness_id) << "  " << e12(s.stiffness_od)
       << "  " << e12(s.mass_id) << "  " << e12(s.mass_od) << "\n";
  item(os, "3.0", "SHAFT MATERIALS");
  os << std::setw(14) << "STARTING NODE" << std::setw(18) << "DENSITY (lb/in^3)" << std::setw(18) << "YOUNG'S MOD (psi)"
     << std::setw(18) << "SHEAR MOD (psi)" << "\n";
  for (const auto& m : d.materials)
    os << std::setw(14) << m.first << "      " << e12(m.density) << "      " << e12(m.E) << "      " << e12(m.G) << "\n";
  item(os, "4.0", "LUMPED INERTIAS");
  os << std::setw(8) << "STATION" << std::setw(14) << "WEIGHT (lb)" << std::setw(20) << "POLAR (lb-in^2)" << std::setw(20)
     << "TRANS. (lb-in^2)" << std::setw(16) << "CG OFFSET (in)" << "\n";
  for (const auto& m : d.masses)
    os << std::setw(8) << m.station << "  " << e12(m.weight) << "        " << e12(m.polar) << "        " << e12(m.transverse)
       << "    " << e12(m.offset) << "\n";
  if (d.lbea > 0) {
    item(os, "5.0", "BEARING LOAD DISTRIBUTION (static: gravity and misalignment)");
    const auto st = runs.records.empty() ? std::vector<const ResultTable*>{} : runs.records.front().tablesOf(tables::static_loads::spec());
    if (st.empty()) os << "  (static_loads was not run)\n";
    else {
      using namespace tables::static_loads;
      const ResultTable& t = *st.front();
      std::vector<int> cols;  // the report: loads and moments
      for (int c : {Bearing, Station, LoadX, LoadY, MomentX, MomentY}) cols.push_back(t.column(c));
      for (int i : cols) {
        const auto& c = t.columns[std::size_t(i)];
        os << std::setw(20) << (c.name + (c.unit.empty() ? "" : " (" + c.unit + ")"));
      }
      os << "\n";
      for (const auto& r : t.rows) {
        for (int i : cols) os << std::setw(20) << cellText(r[std::size_t(i)]);
        os << "\n";
      }
    }
    double w = 0, wz = 0, z = 0;  // rotor weight and CG from the cards
    const double quarter_pi = 0.78539816339744830962;
    for (const auto& s : d.segments) {
      double rho = d.materials.front().density;
      for (const auto& m : d.materials)
        if (m.first <= s.index) rho = m.density;
      const double ws = rho * quarter_pi * (s.mass_od * s.mass_od - s.mass_id * s.mass_id) * s.length;
      w += ws;
      wz += ws * (z + 0.5 * s.length);
      z += s.length;
    }
    std::vector<double> pos{0.0};
    for (const auto& s : d.segments) pos.push_back(pos.back() + s.length);
    for (const auto& m : d.masses) {
      w += m.weight;
      wz += m.weight * (pos[std::size_t(m.station - 1)] + m.offset);
    }
    os << "  TOTAL WEIGHT (lb) " << e12(w) << "    CG LOCATION (in) " << e12(w > 0 ? wz / w : 0.0) << "\n";
  }
}

void levelOneItems(const Deck& d, const Runs& runs, std::ostream& os) {
  item(os, "6.0", "NUMBER OF SPEED GROUPS " + std::to_string(d.ncase));
  item(os, "7.0", std::string("TYPE OF VIBRATION: ") + (d.ltyp == 1 ? "TORSION" : d.ltyp == 2 ? "BENDING" : "TORSION AND BENDING"));
  const auto z = [&] {
    std::vector<double> pos{0.0};
    for (const auto& s : d.segments) pos.push_back(pos.back() + s.length);
    return pos;
  }();
  for (std::size_t gi = 0; gi < d.groups.size(); ++gi) {
    const SpeedGroup& g = d.groups[gi];
    item(os, "8.0", "SPEED GROUP NUMBER " + std::to_string(gi + 1) + (g.lrun == 1 ? "  (synchronous, " : "  (asynchronous, ") +
                        std::to_string(g.points) + " speed points " + e12(g.lo) + " to " + e12(g.hi) + " rpm)");
    if (g.lrun == 0) {
      item(os, "9.0", "EXCITATION FREQUENCIES (Hz)");
      for (const auto& f : g.frequencies) {
        os << "  FREQUENCY GROUP " << f.index << ":";
        const auto grid = f.points == 1 ? std::vector<double>{f.lo} : makeGrid(f.lo, f.hi, f.points, GridSpacing::Geometric);
        for (double x : grid) os << e12(x);
        os << "\n";
      }
    }
    if (d.ltyp != 1) {
      item(os, "11.0", "BENDING END DETERMINANTS");
      determinants(os, runs, gi, g);
    }
    if (d.ltyp != 2 && g.lrun == 0) {
      item(os, "12.0", "TORSIONAL END STIFFNESS");
      using namespace tables::holzer_listing;
      groupRows(os, runs, spec(), -1, Frequency, -1, gi, g,
                {{"frequency", "Hz", Frequency}, {"end torque", "", EndTorque}, {"sign change", "", SignChange}},
                "(holzer_listing was not run)");
    }
    if (d.ltyp != 1 && d.lpri == 0 && d.lbea > 0) {
      item(os, "13.0", "LEVEL I DYNAMIC BEARING DATA");
      os << std::setw(6) << "BRG" << std::setw(8) << "STA" << std::setw(16) << "LOCATION (in)" << std::setw(18)
         << "RADIAL (lb/in)" << std::setw(20) << "ANGULAR (in-lb/rad)" << "\n";
      const auto& set = g.nominal.front();
      for (std::size_t b = 0; b < set.size(); ++b) {
        const int st = d.bearings[b].station;
        os << std::setw(6) << set[b].bearing << std::setw(8) << st << "    " << e12(z[std::size_t(st - 1)]) << "      "
           << e12(set[b].k) << "        " << e12(set[b].k_theta) << "\n";
      }
    }
  }
}

}  // namespace

}  // namespace whirl::deck::detail

namespace whirl::deck {

void printReportLayout(const Deck& d, const std::vector<Results>& records, const std::vector<std::vector<int>>& part_groups,
                       std::ostream& out) {
  detail::Runs runs{records, std::vector<std::size_t>(d.groups.size(), 0)};
  for (std::size_t k = 0; k < part_groups.size(); ++k)
    for (int g : part_groups[k])
      if (g >= 1 && std::size_t(g) <= d.groups.size()) runs.part_of_group[std::size_t(g - 1)] = k;
  out << "Whirl results in the layout of AFAPL-TR-78-6 Part I (output items of Sec. 3.3); Whirl's own tables are in "
         "whirl-report.txt and the CSV files\n";
  detail::rotorItems(d, runs, out);
  detail::levelOneItems(d, runs, out);
  if (d.has_level2) detail::levelTwoItems(d, runs, out);
  for (const auto& r : records)
    for (const auto& w : r.warnings) out << "  ATTENTION: " << w << "\n";
}

}  // namespace whirl::deck
