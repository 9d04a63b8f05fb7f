#include "Study.hpp"

#include <cctype>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <memory>
#include <set>
#include <sstream>

#include "AnalysisSections.hpp"
#include "BearingRevision.hpp"
#include "CampbellStudy.hpp"
#include "ImpedanceStudy.hpp"
#include "ParamText.hpp"
#include "DampedStudy.hpp"
#include "IsolatorStudy.hpp"
#include "Settings.hpp"
#include "StaticLoadFill.hpp"
#include "StaticLoadStudy.hpp"
#include "Sweep.hpp"
#include "TorsionStudy.hpp"
#include "whirl/rotor/LateralModes.hpp"
#include "whirl/rotor/Pedestal.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"

namespace whirl::app {

namespace {

namespace fs = std::filesystem;

/// "linear b=1500 N*s/m k=2e+06 N/m  (file)": parameters given in `written`, printed in `shown`.
std::string describe(const PluginInfo& info, const RawParams& raw, const Units& written, const Units& shown) {
  return info.key + describeParams(info.schema, raw, written, shown) + "  (" + info.source + ")";
}

Whirl parseSenseList(const std::string& text, bool& forward, bool& backward) {
  forward = text == "both" || text == "forward";
  backward = text == "both" || text == "backward";
  if (!forward && !backward)
    throw InputError("study: natural_frequencies.whirl = '" + text + "'; valid: both, forward, backward");
  return forward ? Whirl::Forward : Whirl::Backward;
}

/// Everything needed to run, read and validated before any analysis starts.
struct Plan {
  RotorModel model;
  Units out;  // output unit system
  std::unique_ptr<ElementTransfer> element;
  std::unique_ptr<EigenStrategy> search;
  std::vector<std::unique_ptr<BearingImpedance>> bearings;
  std::vector<const BearingImpedance*> bearing_view;
  std::vector<std::function<void(RunRecord&, std::ostream&)>> analyses;
  std::shared_ptr<ImpedanceContext> impedance;  // Level I / II, shared by impedance analyses
  std::vector<std::shared_ptr<const BearingSet>> revisions;  // Level-II bearings revised per analysis
};

/// The Level-II bearings of analysis `section`: the model's, revised by its bearing.NAME keys.
/// `label` names the analysis (instance) in the run record.
const std::vector<const BearingImpedance*>& levelTwoBearings(Plan& p, const Registry& registry, Settings& s,
                                                              const std::string& section, const std::string& label,
                                                              RunRecord& rec) {
  p.revisions.push_back(reviseBearings(registry, p.model, p.bearing_view, s, section, label, rec.plugins, &p.out));
  return p.revisions.back()->view;
}

void addModeShapeRows(ResultTable& t, const Units& u, const std::string& analysis, const LateralMode& m) {
  for (std::size_t st = 0; st < m.shape.station_node.size(); ++st) {
    const std::size_t node = std::size_t(m.shape.station_node[st]);
    t.rows.push_back({analysis, radPerSecToRpm(m.spin), std::string(name(m.sense)), long(m.number),
                      radPerSecToHz(m.frequency), long(st + 1), u.fromSI(Quantity::Length, m.shape.z[node]),
                      m.shape.deflection[node], u.fromSI(Quantity::Slope, m.shape.slope[node])});
  }
}

ResultTable modeShapeTable(const Units& u) {
  return ResultTable{"mode_shapes", "Mode shapes at the stations (normalised: largest station deflection = 1)",
                     {{"analysis", ""}, {"speed", "rpm", 8}, {"whirl", ""}, {"mode", ""},
                      {"frequency", "Hz", 8}, {"station", ""}, {"z", u.label(Quantity::Length)},
                      {"deflection", "-"}, {"slope", u.label(Quantity::Slope)}},
                     {}};
}

void report(std::ostream& os, const ModalSearchStats& stats, const std::string& table, RunRecord& rec) {
  rec.evaluations[table] += stats.evaluations;
  os << "  (" << stats.evaluations << " characteristic-function evaluations, " << std::fixed
     << std::setprecision(2) << stats.seconds * 1e3 << " ms)\n" << std::defaultfloat;
  for (const auto& w : stats.warnings) {
    os << "  warning: " << w << "\n";
    rec.warnings.push_back(w);
  }
  os << "\n";
}

/// Renumbers modes 1, 2, ... within each (speed, whirl sense) after groups were merged.
void renumber(std::vector<LateralMode>& modes) {
  int number = 0;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const bool next = i == 0 || modes[i].spin != modes[i - 1].spin || modes[i].sense != modes[i - 1].sense;
    number = next ? 1 : number + 1;
    modes[i].number = number;
  }
}

void planNaturalFrequencies(Plan& p, Settings& s) {
  NaturalFrequencyRequest rq;
  for (double rpm : s.reals("natural_frequencies.speeds_rpm", {0.0})) {
    if (rpm < 0.0) throw InputError("study: natural_frequencies.speeds_rpm must be >= 0");
    rq.speeds.push_back(rpmToRadPerSec(rpm));
  }
  const Sweep sweep = readSweep(s, "natural_frequencies", SweepAxis::Frequency, {40, "geometric", 1.0, "points", "spacing"});
  parseSenseList(s.text("natural_frequencies.whirl", "both"), rq.forward, rq.backward);
  rq.shapes = s.boolean("natural_frequencies.mode_shapes", true);
  rq.spacing = sweep.spacing;
  p.analyses.push_back([&p, rq, sweep](RunRecord& rec, std::ostream& os) {
    ModalSearchStats stats;
    auto modes = searchEachGroup(sweep, [&](const SweepGroup& g) {
      const auto one = forGroup(rq, &NaturalFrequencyRequest::nu_min, &NaturalFrequencyRequest::nu_max, g);
      return naturalFrequencies(p.model, *p.element, p.bearing_view, *p.search, one, &stats);
    });
    if (sweep.groups.size() > 1) {
      mergeGroupRoots(modes, [](const LateralMode& m) { return std::make_tuple(m.spin, m.sense == Whirl::Forward ? 0 : 1); },
                      [](const LateralMode& m) { return m.frequency; });
      renumber(modes);
    }
    ResultTable t{"natural_frequencies", "Undamped natural frequencies (lateral, conservative)",
                  {{"speed", "rpm", 8}, {"whirl", ""}, {"mode", ""}, {"frequency", "Hz", 10},
                   {"frequency", "rpm", 10}, {"error estimate", "Hz", 2}},
                  {}};
    ResultTable shapes = modeShapeTable(p.out);
    for (const auto& m : modes) {
      t.rows.push_back({radPerSecToRpm(m.spin), std::string(name(m.sense)), long(m.number),
                        radPerSecToHz(m.frequency), radPerSecToRpm(m.frequency),
                        radPerSecToHz(m.error_estimate)});
      if (rq.shapes) addModeShapeRows(shapes, p.out, "natural_frequencies", m);
    }
    printTable(t, os);
    report(os, stats, t.name, rec);
    rec.tables.push_back(std::move(t));
    if (rq.shapes) rec.tables.push_back(std::move(shapes));
  });
}

void planCriticalSpeeds(Plan& p, Settings& s) {
  CriticalSpeedRequest rq;
  const Sweep sweep = readSweep(s, "critical_speeds", SweepAxis::Speed, {40, "geometric", -1.0, "points", "spacing"});
  rq.spacing = sweep.spacing;
  rq.order = s.real("critical_speeds.order", 1.0);
  if (!(rq.order > 0.0)) throw InputError("study: critical_speeds.order must be positive");
  rq.shapes = s.boolean("critical_speeds.mode_shapes", true);
  p.analyses.push_back([&p, rq, sweep](RunRecord& rec, std::ostream& os) {
    ModalSearchStats stats;
    auto modes = searchEachGroup(sweep, [&](const SweepGroup& g) {
      const auto one = forGroup(rq, &CriticalSpeedRequest::spin_min, &CriticalSpeedRequest::spin_max, g);
      return criticalSpeeds(p.model, *p.element, p.bearing_view, *p.search, one, &stats);
    });
    if (sweep.groups.size() > 1) {
      mergeGroupRoots(modes, [](const LateralMode& m) { return std::make_tuple(int(m.sense)); },
                      [](const LateralMode& m) { return m.spin; });
      for (std::size_t i = 0; i < modes.size(); ++i) modes[i].number = int(i + 1);
    }
    std::ostringstream title;
    title << "Undamped critical speeds (forward whirl, frequency = " << rq.order << " x speed)";
    ResultTable t{"critical_speeds", title.str(),
                  {{"order", "-"}, {"mode", ""}, {"speed", "rpm", 10}, {"frequency", "Hz", 10},
                   {"error estimate", "rpm", 2}},
                  {}};
    ResultTable shapes = modeShapeTable(p.out);
    shapes.name = "critical_speed_shapes";
    shapes.title = "Critical-speed mode shapes at the stations (largest station deflection = 1)";
    for (const auto& m : modes) {
      t.rows.push_back({rq.order, long(m.number), radPerSecToRpm(m.spin), radPerSecToHz(m.frequency),
                        radPerSecToRpm(m.error_estimate)});
      if (rq.shapes) addModeShapeRows(shapes, p.out, "critical_speeds", m);
    }
    printTable(t, os);
    report(os, stats, t.name, rec);
    rec.tables.push_back(std::move(t));
    if (rq.shapes) rec.tables.push_back(std::move(shapes));
  });
}

void printModel(const Plan& p, const Registry& registry, std::ostream& os) {
  const RotorModel& m = p.model;
  const Units& u = p.out;
  const auto z = m.stationPositions();
  os << "Model '" << m.name << "' (" << m.source << "), written in '" << Units::name(m.units.system())
     << "' units, reported in '" << Units::name(u.system()) << "'\n";
  os << "  " << m.stationCount() << " stations, " << m.segments.size() << " segments, length "
     << u.fromSI(Quantity::Length, z.back()) << " " << u.label(Quantity::Length) << ", total mass "
     << u.fromSI(Quantity::Mass, m.totalMass()) << " " << u.label(Quantity::Mass) << ", "
     << m.bodies.size() << " rigid bodies, " << m.bearings.size() << " bearings, "
     << m.constraints.size() << " constraints\n";
  for (const auto& b : m.bearings) {
    os << "  bearing '" << b.name << "' at station " << b.station + 1 << ": " << b.model;
    os << describeParams(registry.info<BearingImpedance>(b.model).schema, b.params, m.units, u) << "\n";
  }
}

/// Plans analysis `r`; `entry` is its name in analysis.run (r or r@label).
void planAnalysis(Plan& p, const Registry& registry, RunRecord& rec, Settings& s, const std::string& r,
                  const std::string& entry) {
  if (r == "natural_frequencies") planNaturalFrequencies(p, s);
  else if (r == "critical_speeds") planCriticalSpeeds(p, s);
  else if (isTorsionAnalysis(r)) planTorsionAnalysis(r, p.model, *p.element, *p.search, p.out, s, p.analyses);
  else if (r == "static_loads") planStaticLoads(p.model, p.bearing_view, p.out, p.analyses);
  else if (isCampbellAnalysis(r)) planCampbell(p.model, *p.element, *p.search, p.bearing_view, s, p.analyses);
  else if (isDampedAnalysis(r))
    planDampedAnalysis(r, registry, p.model, *p.element, levelTwoBearings(p, registry, s, r, entry, rec), p.out, s,
                       p.analyses);
  else if (isImpedanceAnalysis(r))
    planImpedanceAnalysis(r, p.impedance, p.model, *p.element, rec.plugins["element"], *p.search,
                          levelTwoBearings(p, registry, s, r, entry, rec), p.out, s, p.analyses);
  else throw InputError("study: analysis.run entry '" + r + "' is unknown; valid: natural_frequencies, critical_speeds, torsional_frequencies, holzer_listing, torsional_response, resonances, level1_listing, campbell, static_loads, unbalance_response, asynchronous_response, damped_modes, damped_critical_speeds (each optionally as an instance NAME@LABEL)");
}

bool validInstanceLabel(const std::string& label) {
  if (label.empty()) return false;
  for (char c : label)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

/// The analyses planned from index `first` on belong to instance `label`: their result tables
/// are named "<table>@<label>" and titled with the label, so instances never overwrite each other.
void labelInstance(std::vector<std::function<void(RunRecord&, std::ostream&)>>& analyses, std::size_t first,
                   const std::string& label) {
  for (std::size_t i = first; i < analyses.size(); ++i) {
    analyses[i] = [run = std::move(analyses[i]), label](RunRecord& rec, std::ostream& os) {
      const std::size_t before = rec.tables.size();
      os << "[instance " << label << "]\n";
      run(rec, os);
      for (std::size_t t = before; t < rec.tables.size(); ++t) {
        rec.tables[t].name += "@" + label;
        rec.tables[t].title += " [" + label + "]";
      }
    };
  }
}

}  // namespace

RunRecord runStudy(const Registry& registry, const RunOptions& opt, std::ostream& os) {
  if (modelKind(opt.model_path) == "isolated_mass") return runIsolatorStudy(registry, opt, os);
  Plan p;
  p.model = readModelFile(opt.model_path);
  const std::vector<FilledStaticLoad> filled = fillStaticLoads(registry, p.model);  // before the bearings exist
  Settings s;
  std::string study = opt.study_path;
  if (study.empty()) {
    const fs::path beside = fs::path(opt.model_path).parent_path() / "study.ini";
    if (fs::exists(beside)) study = beside.string();
  }
  if (!study.empty()) s.loadIni(study);
  for (const auto& o : opt.overrides) s.applyOverride(o);

  std::string units_name = opt.output_units.empty() ? s.text("analysis.units", "") : opt.output_units;
  if (!opt.output_units.empty()) s.text("analysis.units", "");  // mark read
  p.out = units_name.empty() ? p.model.units : Units(Units::parse(units_name), p.model.units.gravitySI());

  RunRecord rec;
  const std::string element_key = s.text("element.model", "euler_distributed");
  const RawParams element_params = s.section("element", {"model"});
  p.element = registry.make<ElementTransfer>(element_key, element_params, p.model.units, "study [element]");
  const std::string search_key = s.text("search.method", "newton");
  const RawParams search_params = s.section("search", {"method"});
  p.search = registry.make<EigenStrategy>(search_key, search_params, p.model.units, "study [search]");
  for (std::size_t i = 0; i < p.model.bearings.size(); ++i) {
    const auto& b = p.model.bearings[i];
    p.bearings.push_back(registry.make<BearingImpedance>(
        b.model, b.params, p.model.units, b.origin + ": bearing '" + b.name + "'"));
    rec.plugins["bearing " + b.name] = describe(registry.info<BearingImpedance>(b.model), b.params, p.model.units, p.out);
    if (i < p.model.bearing_pedestals.size() && p.model.bearing_pedestals[i]) {  // in series with a pedestal
      p.bearings.push_back(std::make_unique<PedestalBearing>(*p.bearings.back(), *p.model.bearing_pedestals[i]));
      rec.plugins["bearing " + b.name] += describePedestal(*p.model.bearing_pedestals[i], p.out);
    }
    p.bearing_view.push_back(p.bearings.back().get());
  }
  rec.plugins["element"] = describe(registry.info<ElementTransfer>(element_key), element_params, p.model.units, p.out);
  rec.plugins["search"] = describe(registry.info<EigenStrategy>(search_key), search_params, p.model.units, p.out);

  const auto runs = s.words("analysis.run", {"natural_frequencies"});
  std::set<std::string> seen;
  for (const auto& entry : runs) {
    // "name" or "name@label": an instance reads [name@label] over the shared [name] defaults
    const auto at = entry.find('@');
    const std::string r = entry.substr(0, at);
    const std::string label = at == std::string::npos ? "" : entry.substr(at + 1);
    if (at != std::string::npos && !validInstanceLabel(label))
      throw InputError("study: analysis.run entry '" + entry +
                       "': an instance label after '@' is one or more letters, digits, '_' or '-'");
    if (!seen.insert(entry).second)
      throw InputError("study: analysis.run lists '" + entry + "' twice; run an analysis again as separate "
                       "instances with their own sections, e.g. " + r + "@a, " + r + "@b");
    const std::size_t first = p.analyses.size();
    if (!label.empty()) s.beginInstance(r, entry);
    planAnalysis(p, registry, rec, s, r, entry);
    s.endInstance();
    if (!label.empty()) labelInstance(p.analyses, first, label);
  }
  s.section("deck", {});  // card values of a converted deck: printout controls, read by --layout report
  const std::vector<std::string> not_run =
      s.excuseUnread([&runs](const std::string& sec) { return belongsToAnalysesNotRun(sec, runs); });
  s.checkAllUsed();

  rec.info["whirl_version"] = WHIRL_VERSION;
  rec.info["model"] = p.model.name;
  rec.info["model_file"] = opt.model_path;
  rec.info["study_file"] = study;
  rec.info["model_units"] = Units::name(p.model.units.system());
  rec.info["output_units"] = Units::name(p.out.system());
  rec.settings = s.values();
  std::string not_read;
  for (const auto& sec : not_run) not_read += (not_read.empty() ? "[" : ", [") + sec + "]";
  if (!not_read.empty()) rec.info["study_sections_not_read"] = not_read;
  for (const auto& f : filled)
    rec.info["static_load_" + f.bearing + "_" + p.out.label(Quantity::Force)] =
        std::to_string(p.out.fromSI(Quantity::Force, f.load));
  if (opt.validate_only) return rec;

  os << "Whirl " << WHIRL_VERSION << "\n";
  printModel(p, registry, os);
  for (const auto& f : filled)
    os << "  bearing '" << f.bearing << "': static load " << p.out.fromSI(Quantity::Force, f.load) << " "
       << p.out.label(Quantity::Force) << " (from the static load distribution, gravity along +x)\n";
  os << "  study: " << (study.empty() ? std::string("(defaults)") : study) << "\n";
  if (!not_read.empty()) os << "  note: not read (sections of analyses not run now): " << not_read << "\n";
  for (const auto& [role, text] : rec.plugins) os << "  " << role << ": " << text << "\n";
  os << "\n";
  const auto started = std::chrono::steady_clock::now();
  for (auto& run : p.analyses) run(rec, os);
  rec.analysis_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  fs::create_directories(opt.output_dir);
  for (const auto& t : rec.tables) writeCsv(t, (fs::path(opt.output_dir) / (t.name + ".csv")).string());
  writeJson(rec, (fs::path(opt.output_dir) / "results.json").string());
  os << "Results written to " << opt.output_dir << "/ (";
  for (std::size_t i = 0; i < rec.tables.size(); ++i) os << (i ? ", " : "") << rec.tables[i].name << ".csv";
  os << ", results.json)\n";
  return rec;
}

}  // namespace whirl::app
