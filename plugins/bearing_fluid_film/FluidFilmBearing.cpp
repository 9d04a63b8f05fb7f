#include "FluidFilmBearing.hpp"

#include <cmath>
#include <sstream>

#include "FluidFilmTable.hpp"
#include "ReynoldsSolver.hpp"
#include "ShortBearing.hpp"
#include "whirl/bearing/StaticLoadParameter.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/core/CsvReader.hpp"

namespace whirl::plugins::fluid {

namespace {

std::string fmt(double v) { return significant(v, 6); }

// Physical ranges (SI) of the journal, declared with the keys so that one error names the file,
// line, key, value and range (docs/bearings.md): a journal of 0.1 mm .. 10 m, a film from a gas
// (1e-7 Pa*s) to a heavy oil or grease (100 Pa*s), a radial clearance of 10 nm .. 0.1 m.
constexpr double kMinLengthOverDiameter = 0.01, kMaxLengthOverDiameter = 10.0;

void declareJournal(ParamSchema& s) {
  s.real("diameter", std::nullopt, Quantity::Length, "journal (bore) diameter D", 1e-4, 10.0);
  s.real("length", std::nullopt, Quantity::Length, "bearing length L (L/D in [0.01, 10])", 1e-6, 100.0);
  s.real("clearance", std::nullopt, Quantity::Length, "radial clearance C (smaller than the radius)", 1e-8, 0.1);
  s.real("viscosity", std::nullopt, Quantity::Viscosity, "lubricant dynamic viscosity mu", 1e-7, 100.0);
  s.real(kStaticLoadParameter, std::nullopt, Quantity::Force,
         "static bearing load W along +x (omitted or \"auto\": from the rotor's static load distribution)", 1e-6, 1e9);
}

/// "ORIGIN: " of a given parameter (the file and line it was read from), "" otherwise.
std::string placed(const ParamSet& p, const char* name) {
  const std::string o = p.origin(name);
  return o.empty() ? o : o + ": ";
}

}  // namespace

JournalData journalData(const ParamSet& p, const std::string& key) {
  auto need = [&](const char* name, const char* what) {
    if (!p.has(name))
      throw InputError("bearing '" + key + "' needs the parameter '" + name + "' (" + what + ")");
    const double v = p.real(name);
    if (!(v > 0.0))
      throw InputError("bearing '" + key + "': parameter '" + name + "' = " + fmt(v) + " must be > 0");
    return v;
  };
  JournalData j;
  j.diameter = need("diameter", "journal diameter, a length");
  j.length = need("length", "bearing length, a length");
  j.clearance = need("clearance", "radial clearance, a length");
  j.viscosity = need("viscosity", "dynamic viscosity, reyn or Pa*s");
  j.static_load = need(kStaticLoadParameter,
                       "static bearing load, a force; whirl run fills it from the static load distribution");
  if (!(j.clearance < 0.5 * j.diameter))
    throw InputError(placed(p, "clearance") + "bearing '" + key + "': clearance " + fmt(j.clearance) +
                     " m is not smaller than the radius " + fmt(0.5 * j.diameter) + " m");
  const double ld = j.length / j.diameter;
  if (!(ld >= kMinLengthOverDiameter && ld <= kMaxLengthOverDiameter))
    throw InputError(placed(p, "length") + "bearing '" + key + "': L/D = length / diameter = " + fmt(ld) +
                     " is out of range; valid: [" + fmt(kMinLengthOverDiameter) + ", " + fmt(kMaxLengthOverDiameter) + "]");
  return j;
}

FluidFilmBearing::FluidFilmBearing(const JournalData& data, Source source, std::string what, bool cache, bool tilt)
    : data_(data), source_(std::move(source)), what_(std::move(what)), cache_(cache), tilt_(tilt) {}

FilmCharacteristics FluidFilmBearing::characteristics(double spin) const {
  if (!(spin > 0.0)) {
    throw InputError(what_ + ": spin speed " + fmt(radPerSecToRpm(spin)) +
                     " rpm; a fluid-film bearing needs a positive speed (no film at standstill)");
  }
  const double S = sommerfeldNumber(data_, spin);
  if (cache_) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = memo_.find(S); it != memo_.end()) return it->second;
  }
  FilmCharacteristics f;
  try {
    f = source_(S);
  } catch (const InputError& e) {
    throw InputError(what_ + " at " + fmt(radPerSecToRpm(spin)) + " rpm (load " + fmt(data_.static_load) +
                     " N): " + e.what());
  } catch (const NumericalError& e) {
    throw NumericalError(what_ + " at " + fmt(radPerSecToRpm(spin)) + " rpm (load " +
                         fmt(data_.static_load) + " N): " + e.what());
  }
  if (cache_) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (memo_.size() > 4096) memo_.clear();
    memo_.emplace(S, f);
  }
  return f;
}

BearingCoefficients FluidFilmBearing::coefficients(double spin, double) const {
  BearingCoefficients c = dimensional(characteristics(spin), data_, spin);
  if (!tilt_) {
    c.K_angular.setZero();
    c.B_angular.setZero();
  }
  return c;
}

namespace {

/// The `fluid_film_table` bearing of parameters p: a CSV file or a built-in table, its L/D
/// checked against the bearing's unless check_ld = false.
std::unique_ptr<BearingImpedance> makeTableBearing(const ParamSet& p) {
  const JournalData j = journalData(p, "fluid_film_table");
  const bool file = p.has("table"), builtin = !p.text("builtin").empty();
  if (file == builtin)
    throw InputError("bearing 'fluid_film_table' needs exactly one of 'table' (a CSV file) or 'builtin'");
  std::shared_ptr<FluidFilmTable> t;
  if (file) {
    t = std::make_shared<FluidFilmTable>(CsvTable::read(p.text("table")));
  } else {
    for (const auto& [name, text] : builtinTables())
      if (name == p.text("builtin")) t = std::make_shared<FluidFilmTable>(CsvTable::parse(text, "builtin:" + name));
  }
  const double ld = j.length / j.diameter;
  if (p.boolean("check_ld") && std::isfinite(t->lengthOverDiameter()) &&
      std::fabs(t->lengthOverDiameter() - ld) > 0.01 * ld) {
    throw InputError("bearing 'fluid_film_table': table " + t->file() + " is for L/D = " +
                     fmt(t->lengthOverDiameter()) + ", the bearing has L/D = " + fmt(ld) +
                     " (set check_ld = false to use it anyway)");
  }
  return std::make_unique<FluidFilmBearing>(
      j, [t](double S) { return t->at(S); }, "fluid_film_table " + t->file(), false, p.boolean("tilt_coefficients"));
}

/// Registers `fluid_film_table`: a dimensionless coefficient table against S.
void registerTable(Registry& registry) {
  ParamSchema s;
  declareJournal(s);
  s.path("table", "CSV table of dimensionless coefficients against S (docs/bearings.md); or use 'builtin'");
  std::vector<std::string> names;
  for (const auto& t : builtinTables()) names.push_back(t.first);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  names.insert(names.begin(), "");
  s.text("builtin", "", names, "a table shipped with the plugin: " + list);
  s.boolean("check_ld", true, "require the table's L/D (metadata) to match length/diameter within 1 %");
  s.boolean("tilt_coefficients", false, "also return the angular (journal tilt) coefficients of the table");
  registry.add<BearingImpedance>(
      "fluid_film_table",
      "plain journal bearing from a dimensionless coefficient table vs Sommerfeld number (spline in ln S)",
      std::move(s), makeTableBearing);
}

/// Registers `short_bearing`: the closed-form short-bearing (Ocvirk) coefficients.
void registerShortBearing(Registry& registry) {
  ParamSchema s;
  declareJournal(s);
  registry.add<BearingImpedance>(
      "short_bearing", "plain 360 deg journal bearing, closed-form short-bearing (Ocvirk) coefficients",
      std::move(s), [](const ParamSet& p) -> std::unique_ptr<BearingImpedance> {
        const JournalData j = journalData(p, "short_bearing");
        const double ld = j.length / j.diameter;
        return std::make_unique<FluidFilmBearing>(
            j, [ld](double S) { return shortBearing(shortBearingEccentricity(S, ld), ld); }, "short_bearing",
            false);
      });
}

/// The `reynolds_journal` bearing of parameters p: a Reynolds solver on the given grid, or on
/// the one chosen from L/D.
std::unique_ptr<BearingImpedance> makeReynoldsBearing(const ParamSet& p) {
  const JournalData j = journalData(p, "reynolds_journal");
  ReynoldsOptions o;
  o.length_over_diameter = j.length / j.diameter;
  o.groove_width = p.real("groove_width_deg") * 3.14159265358979323846 / 180.0;
  o.cavitation = parseCavitation(p.text("cavitation"));
  const ReynoldsGrid grid =
      automaticGrid(o.length_over_diameter, p.has("grid_theta") ? int(p.integer("grid_theta")) : 0);
  o.n_theta = grid.n_theta;
  o.n_axial = p.has("grid_axial") ? int(p.integer("grid_axial")) : grid.n_axial;
  auto solver = std::make_shared<ReynoldsSolver>(o);
  return std::make_unique<FluidFilmBearing>(
      j, [solver](double S) { return solver->atSommerfeld(S); },
      "reynolds_journal (grid " + std::to_string(o.n_theta) + " x " + std::to_string(o.n_axial) + ")", true,
      p.boolean("tilt_coefficients"));
}

/// Registers `reynolds_journal`: the finite-length Reynolds equation.
void registerReynolds(Registry& registry) {
  ParamSchema s;
  declareJournal(s);
  s.real("groove_width_deg", 0.0, Quantity::Dimensionless,
         "[deg] width of each of two axial grooves at +-90 deg from the load (0: 360 deg film)", 0.0, 89.0);
  s.text("cavitation", "reynolds", {"reynolds", "half_sommerfeld", "none"},
         "film-rupture condition: reynolds (Swift-Stieber), half_sommerfeld (Guembel), none");
  // No default value: an unset grid is chosen from L/D (automaticGrid); the bearing's
  // messages name the grid used.
  auto gridParameter = [&s](const char* key, const char* description, long lo, long hi) {
    ParamSpec spec;
    spec.name = key;
    spec.type = ParamType::Integer;
    spec.min = double(lo);
    spec.max = double(hi);
    spec.description = description;
    s.add(std::move(spec));
  };
  gridParameter("grid_theta",
                "circumferential cells of the finite-difference grid (unset: from L/D, max(240, 14 pi D/L) "
                "rounded up to a multiple of 8, at most 2000; docs/bearings.md)",
                12, 2000);
  gridParameter("grid_axial",
                "axial cells of the finite-difference grid (unset: from L/D and grid_theta, axial cells at most "
                "3 times as long as circumferential ones and at least 24, a multiple of 8; docs/bearings.md)",
                4, 1000);
  s.boolean("tilt_coefficients", false, "also return the angular (journal tilt) coefficients");
  registry.add<BearingImpedance>(
      "reynolds_journal", "plain journal bearing by the finite-length Reynolds equation (slow: for tables and checks)",
      std::move(s), makeReynoldsBearing);
}

}  // namespace

void register_into(Registry& registry) {
  registerTable(registry);
  registerShortBearing(registry);
  registerReynolds(registry);
}

}  // namespace whirl::plugins::fluid
