#include "ReportLayoutImpl.hpp"

#include <array>
#include <iomanip>

#include "whirl/rotor/analyses/DampedTables.hpp"
#include "whirl/rotor/analyses/ImpedanceTables.hpp"
#include "whirl/rotor/analyses/ModalTables.hpp"

namespace whirl::deck::detail {

namespace {

const char* runMode(int irun) {
  switch (irun) {
    case 1: return "CRITICAL SPEED CALCULATION";
    case 2: return "UNBALANCE RESPONSE";
    case 3: return "ASYNCHRONOUS RESONANCE";
    case 4: return "ASYNCHRONOUS RESPONSE";
    default: return "STABILITY ANALYSIS";
  }
}

/// The excitation cards of a combination (Cards 16A-16C), as the report lists them with the orbits.
void excitation(std::ostream& os, const Deck& d, std::size_t g, std::size_t combination, const std::string& unit) {
  const auto& cs = d.level2[g].combinations;
  if (combination >= cs.size() || !cs[combination].has_excitation) return;
  const auto& e = cs[combination].excitation;
  os << "  EXCITATION" << std::setw(10) << "STATION" << std::setw(10) << "TYPE" << std::setw(14) << "F1" << std::setw(12) << "G1"
     << std::setw(12) << "F2" << std::setw(12) << "G2" << "  (" << unit << ")\n";
  for (std::size_t i = 0; i < e.stations.size(); ++i) {
    os << std::setw(10) << i + 1 << std::setw(10) << e.stations[i] << std::setw(10) << (e.types[i] == 2 ? "MOMENT" : "FORCE") << "  ";
    for (double v : e.values[i]) os << e12(v);
    os << "\n";
  }
}

/// A response sweep's orbits at the action stations, against speed or frequency.
void orbitRows(std::ostream& os, const Runs& runs, const TableSpecPtr& spec, std::size_t gi, const SpeedGroup& g, int x,
               const char* x_name, const char* x_unit) {
  using namespace tables::response;
  groupRows(os, runs, spec, Speed, Frequency, -1, gi, g,
            {{x_name, x_unit, x}, {"station", "", Station}, {"major", "in", Major}, {"minor", "in", Minor},
             {"inclination", "deg", Inclination}, {"phase", "deg", Phase}, {"ellipticity", "-", Ellipticity}},
            "(no response rows)");
}

/// The seed_newton iteration record of a damped analysis.
void iterationRows(std::ostream& os, const Runs& runs, const TableSpecPtr& spec, std::size_t gi, const SpeedGroup& g,
                   int igen) {
  using namespace tables::damped_iterations;
  groupRows(os, runs, spec, Speed, Frequency, -1, gi, g,
            {{"iteration", "", Iteration}, {"frequency", "Hz", Frequency}, {"system damping", "", SystemDamping},
             {"modal mass", "-", ModalMass}, {"zeta", "-", Zeta}, {"residue", "-", Residue}, {"D check", "-", DCheck}},
            igen < 0 ? "(no iteration record)" : "(not requested: IGEN >= 0)");
}

/// Item 14.0: the run mode and the action stations.
void summaryItem(std::ostream& os, const Deck& d) {
  const auto& c = d.control;
  item(os, "14.0", "CALCULATION SUMMARY");
  os << "  " << d.ident << "  " << d.title << "\n  LEVEL II RUN MODE: " << runMode(c.irun) << "\n";
  if (c.irun == 4) os << "  TYPE OF EXCITATION: " << (c.itype == 1 ? "SPACE FIXED" : "WHIRLING") << "\n";
  os << "  TORSIONAL EXCITATION STATIONS:";
  for (std::size_t i = 0; i < d.action_stations.size(); ++i) {
    const int k = d.action_codes[i];
    if (k == 2 || k == 5 || k == 6 || k == 8) os << " " << d.action_stations[i];
  }
  os << "\n  BENDING EXCITATION STATIONS:";
  for (std::size_t i = 0; i < d.action_stations.size(); ++i)
    if (d.action_codes[i] != 2) os << " " << d.action_stations[i];
  os << "\n";
}

/// Item 16.0: the Level II bearing data of the first combination of each speed group.
void bearingDataItem(std::ostream& os, const Deck& d) {
  item(os, "16.0", "LEVEL II BEARING DATA (first speed-frequency combination of each speed group)");
  const char* names[8] = {"KXX", "BXX", "KXY", "BXY", "KYX", "BYX", "KYY", "BYY"};
  for (std::size_t g = 0; g < d.groups.size(); ++g) {
    os << "  SPEED GROUP " << g + 1 << "\n" << std::setw(6) << "BRG" << std::setw(6) << "STA" << std::setw(9) << "TYPE";
    for (const char* n : names) os << std::setw(12) << n;
    os << "\n";
    const auto& nom = d.groups[g].nominal.front();
    for (std::size_t b = 0; b < d.bearings.size(); ++b)
      for (int type : {1, 2}) {
        std::array<double, 8> k{};
        k[0] = k[6] = type == 1 ? nom[b].k : nom[b].k_theta;
        for (const auto& r : d.level2[g].combinations.front().revisions)
          if (r.station == d.bearings[b].station && r.type == type) k = r.c;
        if (type == 2 && k == std::array<double, 8>{}) continue;
        os << std::setw(6) << b + 1 << std::setw(6) << d.bearings[b].station << std::setw(9) << (type == 1 ? "RADIAL" : "ANGULAR");
        for (double x : k) os << e12(x);
        os << "\n";
      }
  }
}

/// Item 18.0 of a speed group (IRUN 1): its critical speeds and their mode shapes.
void criticalSpeedItems(std::ostream& os, const Deck& d, const Runs& runs, std::size_t gi, const SpeedGroup& g) {
  item(os, "18.0", "CRITICAL SPEED CALCULATION (co-rotational roots)");
  {
    using namespace tables::critical_speeds;
    groupRows(os, runs, spec(), Speed, Frequency, -1, gi, g,
              {{"mode", "", Mode}, {"speed", "rpm", Speed}, {"frequency", "Hz", Frequency}}, "NO CRITICAL SPEED IN THIS GROUP");
  }
  os << "  MODE SHAPES AT THE ACTION STATIONS (normalised to the largest deflection)\n";
  {
    using namespace tables::mode_shapes;
    groupRows(os, runs, criticalSpec(), Speed, Frequency, Station, gi, g,
              {{"frequency", "Hz", Frequency}, {"station", "", Station}, {"z", "in", Z}, {"deflection", "-", Deflection},
               {"slope", "", Slope}},
              "(no mode shapes)", d.action_stations);
  }
}

/// Items 19.1-19.3 of a speed group (IRUN 2): unbalance, orbits, iteration record, damped modes.
void unbalanceItems(std::ostream& os, const Deck& d, const Runs& runs, std::size_t gi, const SpeedGroup& g) {
  const auto& c = d.control;
  item(os, "19.1", "UNBALANCE RESPONSE: EXCITATION AND RESPONSE ORBITS");
  excitation(os, d, gi, 0, "in-oz, forward: F in phase, G leading by 90 deg");
  orbitRows(os, runs, tables::response::unbalance().orbits, gi, g, tables::response::Speed, "speed", "rpm");
  item(os, "19.2", "ITERATION RECORD");
  iterationRows(os, runs, tables::damped_iterations::criticalSpec(), gi, g, c.igen);
  item(os, "19.3", "DAMPED NATURAL MODES");
  {
    using namespace tables::damped_modes;
    groupRows(os, runs, criticalSpec(), Speed, AbsS, -1, gi, g,
              {{"speed", "rpm", Speed}, {"frequency", "Hz", AbsS}, {"zeta", "-", Zeta}, {"system damping", "", SystemDamping}},
              c.igen == 0 ? "(not requested: IGEN = 0)" : "(no damped mode found)");
  }
}

/// Item 20.0 of a speed group (IRUN 3): its asynchronous resonances and their mode shapes.
void resonanceItems(std::ostream& os, const Runs& runs, std::size_t gi, const SpeedGroup& g) {
  item(os, "20.0", "ASYNCHRONOUS RESONANCE");
  {
    using namespace tables::resonances;
    groupRows(os, runs, spec(), Speed, Frequency, -1, gi, g,
              {{"speed", "rpm", Speed}, {"whirl", "", Whirl}, {"mode", "", Mode}, {"frequency", "Hz", Frequency}},
              "NO RESONANCE IN THIS GROUP");
  }
  os << "  MODE SHAPES\n";
  {
    using namespace tables::resonance_orbits;
    groupRows(os, runs, spec(), Speed, Frequency, -1, gi, g,
              {{"frequency", "Hz", Frequency}, {"station", "", Station}, {"dof", "", Dof}, {"major", "-", Major},
               {"minor", "-", Minor}, {"phase", "deg", Phase}},
              "(no mode shapes)");
  }
}

/// Items 21.1-21.3 (IRUN 4: excitation and orbits first) or 22.0 (IRUN 5) of a speed group: the
/// iteration record and the damped modes.
void dampedItems(std::ostream& os, const Deck& d, const Runs& runs, std::size_t gi, const SpeedGroup& g) {
  const auto& c = d.control;
  if (c.irun == 4) {
    item(os, "21.1", "ASYNCHRONOUS RESPONSE: EXCITATION AND RESPONSE ORBITS");
    std::size_t first = 0;
    for (const auto& f : g.frequencies) {
      os << "  FREQUENCY GROUP " << f.index << "\n";
      excitation(os, d, gi, first, c.itype == 1 ? "lb or in-lb; 1 = vertical (x), 2 = horizontal (y)"
                                                : "lb or in-lb; 1 = forward, 2 = backward whirl");
      first += std::size_t(f.points);
    }
    orbitRows(os, runs, tables::response::asynchronous().orbits, gi, g, tables::response::Frequency, "frequency", "Hz");
  }
  item(os, c.irun == 4 ? "21.2" : "22.0", "ITERATION RECORD");
  iterationRows(os, runs, tables::damped_iterations::spec(), gi, g, c.igen);
  item(os, c.irun == 4 ? "21.3" : "22.0", "DAMPED NATURAL MODES (stability: zeta < 0 unstable)");
  {
    using namespace tables::damped_modes;
    groupRows(os, runs, spec(), Speed, AbsS, -1, gi, g,
              {{"whirl", "", Whirl}, {"frequency", "Hz", AbsS}, {"zeta", "-", Zeta}, {"log decrement", "-", LogDecrement},
               {"stability", "", Stability}},
              c.igen == 0 ? "(not requested: IGEN = 0)" : "(no damped mode found)");
  }
}

}  // namespace

/// The Level II items 14.0-22.0: the summary, the bearing data and the items of every speed group.
void levelTwoItems(const Deck& d, const Runs& runs, std::ostream& os) {
  const auto& c = d.control;
  summaryItem(os, d);
  if (c.ipri == 0 && (d.lbea > 0 || c.ibrg > 0)) bearingDataItem(os, d);
  for (std::size_t gi = 0; gi < d.groups.size(); ++gi) {
    const SpeedGroup& g = d.groups[gi];
    os << "\n  --- SPEED GROUP " << gi + 1 << " ---";
    switch (c.irun) {
      case 1: criticalSpeedItems(os, d, runs, gi, g); break;
      case 2: unbalanceItems(os, d, runs, gi, g); break;
      case 3: resonanceItems(os, runs, gi, g); break;
      default: dampedItems(os, d, runs, gi, g);
    }
  }
}

}  // namespace whirl::deck::detail
