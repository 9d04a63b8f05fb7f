#include "IsolatorStudy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <memory>
#include <sstream>

#include "Progress.hpp"
#include "Settings.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/isolator/BaseInput.hpp"
#include "whirl/isolator/BasePsd.hpp"
#include "whirl/isolator/ExactTransient.hpp"
#include "whirl/io/IsolatedMassReader.hpp"
#include "whirl/isolator/IsolatorOde.hpp"
#include "whirl/isolator/RandomResponse.hpp"
#include "whirl/isolator/ShockSpectrum.hpp"
#include "whirl/isolator/SineResponse.hpp"
#include "whirl/isolator/StaticAcceleration.hpp"
#include "whirl/io/TimeHistoryReader.hpp"
#include "whirl/isolator/Transmissibility.hpp"

namespace whirl::app {

namespace {

namespace fs = std::filesystem;
using namespace whirl::isolator;
using Clock = std::chrono::steady_clock;

const char* const kAnalyses[] = {"modes", "transmissibility", "sine", "random", "half_sine", "arbitrary", "static"};

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string show(double v, int precision = 6) {
  std::ostringstream os;
  os << std::setprecision(precision) << v;
  return os.str();
}

/// Validated settings of one study section, with the raw entries for messages.
struct Section {
  std::string name;
  RawParams raw;
  ParamSet p;
  std::string origin(const std::string& key) const {
    auto it = raw.find(key);
    return it != raw.end() ? it->second.origin : "study: key '" + name + "." + key + "'";
  }
  const std::string& text(const std::string& key) const { return p.text(key); }
  /// A required text value (schema default "").
  std::string required(const std::string& key, const std::string& what) const {
    const std::string& v = p.text(key);
    if (v.empty()) throw InputError("study: key '" + name + "." + key + "' is required (" + what + ")");
    return v;
  }
  std::vector<double> numbers(const std::string& key) const {
    std::vector<double> out;
    std::string cur;
    for (char c : p.text(key) + ",") {
      if (c == ',' || c == ' ' || c == '\t') {
        if (cur.empty()) continue;
        char* end = nullptr;
        const double v = std::strtod(cur.c_str(), &end);
        if (*end != '\0' || !std::isfinite(v))
          throw InputError(origin(key) + " = '" + p.text(key) + "': '" + cur + "' is not a finite number");
        out.push_back(v);
        cur.clear();
      } else {
        cur += c;
      }
    }
    return out;
  }
  Axis axis(const std::string& key) const { return parseAxis(required(key, "x, y or z"), origin(key)); }
};

Section readSection(Settings& s, const std::string& name, const ParamSchema& schema, const Units& units) {
  Section sec;
  sec.name = name;
  sec.raw = s.section(name, {});
  sec.p = schema.validate(sec.raw, units, "study [" + name + "]");
  return sec;
}

/// Everything needed to run, read and validated before any analysis starts.
struct Plan {
  IsolatedMassFile file;
  std::unique_ptr<SixDofSystem> system;
  Units out;
  std::unique_ptr<TimeIntegrator> integrator;
  std::string integrator_key;
  RawParams integrator_params;
  double srs_f_min = 10.0, srs_f_max = 2000.0, srs_q = 10.0;
  int srs_ppo = 6;
  bool write_histories = true;
  bool dry_run = false;  ///< validating the settings of an analysis that is not run
  std::string output_dir;
  std::vector<std::function<void(RunRecord&, std::ostream&)>> analyses;
  std::vector<std::string> csv_only;  ///< files written besides the tables (histories)
};

// ---- units of the report ------------------------------------------------------------------------

std::string unitOf(const Plan& p, Quantity q) { return p.out.label(q); }
double toOut(const Plan& p, Quantity q, double si) { return p.out.fromSI(q, si) + 0.0; }  // + 0.0: no "-0"

const Channel& channel(const Plan& p, int c) { return p.system->channels().channels[std::size_t(c)]; }

// ---- model summary --------------------------------------------------------------------------------

void printModel(const Plan& p, const std::string& study, std::ostream& os) {
  const IsolatedMassModel& m = p.system->model();
  const Units& u = p.out;
  os << "Model '" << m.name << "' (" << m.source << "), written in '" << Units::name(m.units.system())
     << "' units, reported in '" << Units::name(u.system()) << "'; 1 G = "
     << show(u.fromSI(Quantity::Acceleration, m.units.gravitySI()), 8) << " " << u.label(Quantity::Acceleration) << "\n";
  os << "  rigid body: mass " << show(u.fromSI(Quantity::Mass, m.mass)) << " " << u.label(Quantity::Mass)
     << ", inertia about the CG Jxx " << show(u.fromSI(Quantity::Inertia, m.inertia(0, 0))) << ", Jyy "
     << show(u.fromSI(Quantity::Inertia, m.inertia(1, 1))) << ", Jzz " << show(u.fromSI(Quantity::Inertia, m.inertia(2, 2)))
     << " " << u.label(Quantity::Inertia);
  if (m.inertia(0, 1) != 0.0 || m.inertia(0, 2) != 0.0 || m.inertia(1, 2) != 0.0)
    os << " (products Jxy " << show(u.fromSI(Quantity::Inertia, m.inertia(0, 1))) << ", Jxz "
       << show(u.fromSI(Quantity::Inertia, m.inertia(0, 2))) << ", Jyz " << show(u.fromSI(Quantity::Inertia, m.inertia(1, 2)))
       << ")";
  os << "\n  damping: ";
  if (m.modal_damping.given()) {
    if (m.modal_damping.ratios.size() == 1)
      os << "modal, ratio " << show(m.modal_damping.ratios[0]) << " for all modes (Q = " << show(0.5 / m.modal_damping.ratios[0]) << ")";
    else {
      os << "modal, ratios";
      for (double z : m.modal_damping.ratios) os << " " << show(z);
    }
  } else {
    os << "no modal damping";
  }
  if (m.hasIsolatorDamping()) os << "; isolator dampers (non-classical damping: complex modes)";
  os << "\n  study: " << (study.empty() ? std::string("(model file [study] tables only)") : study) << "\n";
  for (const auto& w : m.warnings) os << "  warning: " << w << "\n";
}

ResultTable isolatorTable(const Plan& p) {
  const IsolatedMassModel& m = p.system->model();
  const std::string L = unitOf(p, Quantity::Length), K = unitOf(p, Quantity::Stiffness);
  ResultTable t{"isolators", "Isolators (position relative to the CG, stiffness per axis)",
                {{"isolator", ""}, {"x", L}, {"y", L}, {"z", L}, {"kx", K}, {"ky", K}, {"kz", K}},
                {}};
  const bool rot = std::any_of(m.isolators.begin(), m.isolators.end(), [](const Isolator& i) { return i.rotational_stiffness.any(); });
  const bool dmp = m.hasIsolatorDamping();
  if (rot)
    for (const char* a : {"krx", "kry", "krz"}) t.columns.push_back({a, unitOf(p, Quantity::AngularStiffness)});
  if (dmp) {
    for (const char* a : {"cx", "cy", "cz"}) t.columns.push_back({a, unitOf(p, Quantity::Damping)});
    for (const char* a : {"crx", "cry", "crz"}) t.columns.push_back({a, unitOf(p, Quantity::AngularDamping)});
  }
  for (std::size_t i = 0; i < m.isolators.size(); ++i) {
    const Isolator& iso = m.isolators[i];
    const Vector3d r = m.arm(i);
    std::vector<Cell> row{iso.name};
    for (int a = 0; a < 3; ++a) row.emplace_back(toOut(p, Quantity::Length, r[a]));
    for (int a = 0; a < 3; ++a) row.emplace_back(toOut(p, Quantity::Stiffness, iso.stiffness[a]));
    if (rot)
      for (int a = 0; a < 3; ++a) row.emplace_back(toOut(p, Quantity::AngularStiffness, iso.rotational_stiffness[a]));
    if (dmp) {
      for (int a = 0; a < 3; ++a) row.emplace_back(toOut(p, Quantity::Damping, iso.damping[a]));
      for (int a = 0; a < 3; ++a) row.emplace_back(toOut(p, Quantity::AngularDamping, iso.rotational_damping[a]));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

// ---- shared row builders -------------------------------------------------------------------------

/// Columns for the 12 CG channels: acceleration x, y, z [G], angular acceleration, relative
/// displacement x, y, z, relative rotation.
std::vector<Column> cgColumns(const Plan& p, const std::string& suffix = "") {
  std::vector<Column> c;
  for (int j = 0; j < 12; ++j) {
    const int ch = j < 6 ? ChannelSet::kAcceleration + j : j - 6;
    c.push_back({channel(p, ch).name + suffix, unitOf(p, channel(p, ch).quantity)});
  }
  return c;
}
void appendCg(const Plan& p, const Eigen::VectorXd& v, std::vector<Cell>& row) {
  for (int j = 0; j < 12; ++j) {
    const int ch = j < 6 ? ChannelSet::kAcceleration + j : j - 6;
    row.emplace_back(toOut(p, channel(p, ch).quantity, v[ch]));
  }
}
/// Isolator deflections (x, y, z per isolator) as rows.
ResultTable isolatorValues(const Plan& p, const std::string& name, const std::string& title, const Eigen::VectorXd& v,
                           const std::string& what) {
  const std::string L = unitOf(p, Quantity::Length);
  ResultTable t{name, title, {{"isolator", ""}, {what + " x", L}, {what + " y", L}, {what + " z", L}}, {}};
  const auto& m = p.system->model();
  for (std::size_t i = 0; i < m.isolators.size(); ++i) {
    std::vector<Cell> row{m.isolators[i].name};
    for (int a = 0; a < 3; ++a) row.emplace_back(toOut(p, Quantity::Length, v[ChannelSet::kIsolators + 3 * int(i) + a]));
    t.rows.push_back(std::move(row));
  }
  return t;
}

void emit(RunRecord& rec, std::ostream& os, ResultTable t, bool print = true) {
  if (print) {
    printTable(t, os);
    os << "\n";
  }
  rec.tables.push_back(std::move(t));
}

// ---- modes ----------------------------------------------------------------------------------------

void planModes(Plan& p) {
  p.analyses.push_back([&p](RunRecord& rec, std::ostream& os) {
    const SixDofSystem& s = *p.system;
    const ModalResult& m = s.modes();
    const auto& dof = dofNames();
    ResultTable f{"natural_frequencies", "Natural frequencies, modal damping and effective-mass fractions",
                  {{"mode", ""}, {"frequency", "Hz", 7}, {"damping ratio", "-", 4}},
                  {}};
    for (int j = 0; j < 6; ++j) f.columns.push_back({std::string("m_eff ") + dof[std::size_t(j)], "%", 4});
    for (int r = 0; r < 6; ++r) {
      std::vector<Cell> row{long(r + 1), m.frequencyHz(r), s.modalDampingRatios()[r]};
      for (int j = 0; j < 6; ++j) row.emplace_back(100.0 * m.effective_mass(r, j) / s.M()(j, j));
      f.rows.push_back(std::move(row));
    }
    emit(rec, os, std::move(f));

    const std::string St = unitOf(p, Quantity::ModeShapeTranslation), Sr = unitOf(p, Quantity::ModeShapeRotation);
    ResultTable sh{"mode_shapes", "Mode shapes, mass-normalised (phi^T M phi = 1)", {{"mode", ""}}, {}};
    const std::string Pt = unitOf(p, Quantity::ParticipationTranslation), Pr = unitOf(p, Quantity::ParticipationRotation);
    ResultTable pf{"participation_factors", "Participation factors Gamma = phi^T M e (rigid-body directions about the CG)",
                   {{"mode", ""}}, {}};
    const std::string Ma = unitOf(p, Quantity::Mass), In = unitOf(p, Quantity::Inertia);
    ResultTable em{"effective_mass", "Effective modal mass Gamma^2 (totals: the mass and the inertias about the CG)",
                   {{"mode", ""}}, {}};
    for (int j = 0; j < 6; ++j) {
      sh.columns.push_back({dof[std::size_t(j)], j < 3 ? St : Sr, 5});
      pf.columns.push_back({dof[std::size_t(j)], j < 3 ? Pt : Pr, 5});
      em.columns.push_back({dof[std::size_t(j)], j < 3 ? Ma : In, 5});
    }
    for (int r = 0; r < 6; ++r) {
      std::vector<Cell> a{long(r + 1)}, b{long(r + 1)}, c{std::to_string(r + 1)};
      for (int j = 0; j < 6; ++j) {
        a.emplace_back(toOut(p, j < 3 ? Quantity::ModeShapeTranslation : Quantity::ModeShapeRotation, m.shapes(j, r)));
        b.emplace_back(toOut(p, j < 3 ? Quantity::ParticipationTranslation : Quantity::ParticipationRotation, m.participation(r, j)));
        c.emplace_back(toOut(p, j < 3 ? Quantity::Mass : Quantity::Inertia, m.effective_mass(r, j)));
      }
      sh.rows.push_back(std::move(a));
      pf.rows.push_back(std::move(b));
      em.rows.push_back(std::move(c));
    }
    std::vector<Cell> total{std::string("total")};
    const Vector6d t = m.totals();
    for (int j = 0; j < 6; ++j) total.emplace_back(toOut(p, j < 3 ? Quantity::Mass : Quantity::Inertia, t[j]));
    em.rows.push_back(std::move(total));
    double worst = 0.0;
    for (int j = 0; j < 6; ++j) worst = std::max(worst, std::fabs(t[j] - s.M()(j, j)) / s.M()(j, j));
    emit(rec, os, std::move(sh));
    emit(rec, os, std::move(pf));
    printTable(em, os);
    os << "  check: effective-mass totals equal m, Jxx, Jyy, Jzz within a relative " << show(worst, 2) << "\n\n";
    rec.tables.push_back(std::move(em));
    const DampedModes& dm = s.dampedModes();
    if (!dm.classical) {
      ResultTable d{"damped_modes", "Damped (complex) modes of the non-classically damped system",
                    {{"mode", ""}, {"frequency |lambda|/2pi", "Hz", 7}, {"damped frequency", "Hz", 7}, {"damping ratio", "-", 4}},
                    {}};
      for (int k = 0; k < dm.count; ++k)
        d.rows.push_back({long(k + 1), dm.frequencyHz(k), std::fabs(dm.lambda[k].imag()) / kTwoPi, dm.dampingRatio(k)});
      emit(rec, os, std::move(d));
    }
  });
}

// ---- transmissibility -----------------------------------------------------------------------------

std::vector<double> frequencyGrid(double f0, double f1, long n, bool log) {
  std::vector<double> f;
  for (long k = 0; k < n; ++k) {
    const double s = double(k) / double(n - 1);
    f.push_back(log ? f0 * std::pow(f1 / f0, s) : f0 + (f1 - f0) * s);
  }
  return f;
}

void planTransmissibility(Plan& p, Settings& s) {
  ParamSchema sc;
  sc.text("axes", "x, y, z", {}, "input axes (list of x, y, z)");
  sc.real("f_start_hz", 1.0, Quantity::Frequency, "first frequency", 1e-9);
  sc.real("f_end_hz", 2000.0, Quantity::Frequency, "last frequency", 1e-9);
  sc.integer("points", 1000, "number of frequencies", 2, 10000000);
  sc.text("spacing", "log", {"log", "linear"}, "frequency spacing");
  const Section sec = readSection(s, "transmissibility", sc, p.file.model.units);
  const double f0 = sec.p.real("f_start_hz"), f1 = sec.p.real("f_end_hz");
  if (!(f1 > f0))
    throw InputError(sec.origin("f_end_hz") + ": f_end_hz = " + show(f1) + " Hz must exceed f_start_hz = " + show(f0) + " Hz");
  const auto freqs = frequencyGrid(f0, f1, sec.p.integer("points"), sec.text("spacing") == "log");
  std::vector<Axis> axes;
  std::string cur;
  for (char c : sec.text("axes") + ",") {
    if (c == ',' || c == ' ') {
      if (!cur.empty()) axes.push_back(parseAxis(cur, sec.origin("axes")));
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (axes.empty()) throw InputError(sec.origin("axes") + " is empty; valid: a list of x, y, z");
  p.analyses.push_back([&p, freqs, axes](RunRecord& rec, std::ostream& os) {
    const auto t0 = Clock::now();
    ResultTable peaksT{"transmissibility_peaks", "Transmissibility peaks over the grid (acceleration G/G, relative displacement per G)",
                       {{"input", ""}, {"response", ""}, {"peak", ""}, {"unit", ""}, {"at", "Hz", 6}},
                       {}};
    const double g = p.system->model().units.gravitySI();
    for (Axis a : axes) {
      const FrequencyResponseTable t = transmissibility(*p.system, a, freqs);
      ResultTable csv{std::string("transmissibility_") + axisName(a),
                      std::string("Transmissibility, base acceleration along ") + axisName(a),
                      {{"frequency", "Hz"}},
                      {}};
      for (int j = 0; j < 12; ++j) {
        const int ch = j < 6 ? ChannelSet::kAcceleration + j : j - 6;
        const Quantity q = channel(p, ch).quantity;
        csv.columns.push_back({channel(p, ch).name, q == Quantity::AccelerationG ? "G/G" : unitOf(p, q) + "/G"});
      }
      for (std::size_t i = 0; i < freqs.size(); ++i) {
        std::vector<Cell> row{freqs[i]};
        for (int j = 0; j < 12; ++j) {
          const int ch = j < 6 ? ChannelSet::kAcceleration + j : j - 6;
          const Quantity q = channel(p, ch).quantity;
          const double mag = std::abs(t.values(Eigen::Index(i), ch));
          row.emplace_back(q == Quantity::AccelerationG ? mag : toOut(p, q, mag * g));
        }
        csv.rows.push_back(std::move(row));
      }
      const auto pk = peaks(t);
      for (int j = 0; j < 12; ++j) {
        const int ch = j < 6 ? ChannelSet::kAcceleration + j : j - 6;
        const Quantity q = channel(p, ch).quantity;
        const double m = pk[std::size_t(ch)].magnitude;
        if (m == 0.0) continue;  // zero by symmetry (decoupled DOFs)
        const bool isAcc = q == Quantity::AccelerationG;
        const double v = isAcc ? m : toOut(p, q, m * g);
        peaksT.rows.push_back({std::string(axisName(a)), channel(p, ch).name, v,
                               isAcc ? std::string("G/G") : unitOf(p, q) + "/G", pk[std::size_t(ch)].frequency_hz});
      }
      rec.tables.push_back(std::move(csv));
    }
    printTable(peaksT, os);
    os << "  (" << freqs.size() << " frequencies from " << show(freqs.front()) << " to " << show(freqs.back())
       << " Hz per input axis; curves in transmissibility_<axis>.csv; " << std::fixed << std::setprecision(2)
       << msSince(t0) << " ms)\n\n" << std::defaultfloat;
    rec.tables.push_back(std::move(peaksT));
  });
}

// ---- sine -----------------------------------------------------------------------------------------

void planSine(Plan& p, Settings& s) {
  ParamSchema sc;
  sc.text("axis", "", {}, "input axis x, y or z");
  sc.real("amplitude_g", 1.0, Quantity::AccelerationG, "base acceleration amplitude (peak) [G]");
  sc.text("frequency_hz", "", {}, "excitation frequencies [Hz] (list)");
  const Section sec = readSection(s, "sine", sc, p.file.model.units);
  const Axis axis = sec.axis("axis");
  const double amp = sec.p.real("amplitude_g");
  sec.required("frequency_hz", "a list of excitation frequencies in Hz");
  const auto freqs = sec.numbers("frequency_hz");
  for (double f : freqs)
    if (!(f > 0.0)) throw InputError(sec.origin("frequency_hz") + ": frequency " + show(f) + " Hz must be positive");
  p.analyses.push_back([&p, axis, amp, freqs](RunRecord& rec, std::ostream& os) {
    const double g = p.system->model().units.gravitySI();
    std::ostringstream title;
    title << "Steady sine base input " << show(amp / g) << " G along " << axisName(axis)
          << ": response amplitudes at the CG";
    ResultTable t{"sine", title.str(), {{"frequency", "Hz", 6}}, {}};
    for (auto& c : cgColumns(p)) t.columns.push_back(c);
    std::vector<ResultTable> iso;
    for (double f : freqs) {
      const SineResult r = sineResponse(*p.system, axis, amp, f);
      std::vector<Cell> row{f};
      appendCg(p, r.response, row);
      t.rows.push_back(std::move(row));
      iso.push_back(isolatorValues(p, "sine_isolators_" + show(f), "Isolator deflection amplitudes at " + show(f) + " Hz",
                                   r.response, "deflection"));
    }
    emit(rec, os, std::move(t));
    for (auto& i : iso) emit(rec, os, std::move(i));
  });
}

// ---- random ---------------------------------------------------------------------------------------

void planRandom(Plan& p, Settings& s) {
  ParamSchema sc;
  sc.text("axis", "", {}, "input axis x, y or z");
  sc.text("psd", "", {}, "base PSD as (frequency [Hz], PSD [G^2/Hz]) pairs");
  sc.path("psd_file", "base PSD table file: two columns frequency [Hz], PSD [G^2/Hz]");
  sc.real("tolerance", 1e-10, Quantity::Dimensionless, "relative accuracy of every mean square", 1e-14, 1e-3);
  sc.integer("points_per_octave", 24, "frequency resolution of the response PSD curves (random_psd.csv)", 1, 96);
  const Section sec = readSection(s, "random", sc, p.file.model.units);
  const Axis axis = sec.axis("axis");
  const bool inline_psd = !sec.text("psd").empty();
  if (inline_psd == sec.p.has("psd_file"))
    throw InputError("study [random]: give the base PSD either as 'psd' (pairs of Hz, G^2/Hz) or as 'psd_file'");
  std::vector<double> f, v;
  std::string origin;
  if (inline_psd) {
    const auto n = sec.numbers("psd");
    origin = sec.origin("psd");
    if (n.size() % 2 != 0 || n.size() < 4)
      throw InputError(origin + ": expected pairs (frequency [Hz], PSD [G^2/Hz]), at least two; " +
                       std::to_string(n.size()) + " numbers given");
    for (std::size_t i = 0; i < n.size(); i += 2) {
      f.push_back(n[i]);
      v.push_back(n[i + 1]);
    }
  } else {
    const std::string file = sec.text("psd_file");
    const TimeHistory h = readTwoColumnTable(file, "frequency [Hz]", "PSD [G^2/Hz]");
    origin = file;
    f = h.time;
    v = h.accel;
  }
  const double g = p.file.model.units.gravitySI();
  for (auto& x : v) x *= g * g;
  const auto psd = std::make_shared<BasePsd>(f, v, origin);
  RandomOptions opt;
  opt.relative_tolerance = sec.p.real("tolerance");
  const int ppo = int(sec.p.integer("points_per_octave"));
  p.analyses.push_back([&p, axis, psd, opt, ppo, g](RunRecord& rec, std::ostream& os) {
    const auto t0 = Clock::now();
    const RandomResult r = randomResponse(*p.system, axis, *psd, opt);
    const double ms = msSince(t0);
    std::ostringstream title;
    title << "Random base input along " << axisName(axis) << ": " << psd->frequencies().size() << "-point PSD "
          << show(psd->fmin()) << " .. " << show(psd->fmax()) << " Hz, " << show(r.input_rms / g, 5)
          << " GRMS; RMS response at the CG";
    ResultTable t{"random", title.str(), {{"input", "GRMS", 6}}, {}};
    for (auto& c : cgColumns(p, " rms")) t.columns.push_back(c);
    std::vector<Cell> row{r.input_rms / g};
    appendCg(p, r.rms, row);
    t.rows.push_back(std::move(row));
    printTable(t, os);
    os << "  (adaptive Gauss-Kronrod in ln f split at the table points and modal half-power points: " << r.intervals
       << " intervals, " << r.evaluations << " evaluations, estimated relative error " << show(r.error_estimate, 2)
       << "; " << std::fixed << std::setprecision(2) << ms << " ms)\n\n" << std::defaultfloat;
    rec.tables.push_back(std::move(t));
    emit(rec, os, isolatorValues(p, "random_isolators", "RMS isolator deflection", r.rms, "deflection rms"));
    // response PSD curves
    std::vector<double> fr = srsFrequencies(psd->fmin(), psd->fmax(), ppo);
    if (fr.back() < psd->fmax() * (1.0 - 1e-12)) fr.push_back(psd->fmax());
    const Eigen::MatrixXd P = responsePsd(*p.system, axis, *psd, fr);
    ResultTable c{"random_psd", "Response PSD at the CG", {{"frequency", "Hz"}, {"input", "G^2/Hz"}}, {}};
    for (int j = 0; j < 12; ++j) {
      const int ch = j < 6 ? ChannelSet::kAcceleration + j : j - 6;
      c.columns.push_back({channel(p, ch).name, unitOf(p, psdQuantity(channel(p, ch).quantity))});
    }
    for (std::size_t i = 0; i < fr.size(); ++i) {
      std::vector<Cell> row2{fr[i], (*psd)(fr[i]) / (g * g)};
      for (int j = 0; j < 12; ++j) {
        const int ch = j < 6 ? ChannelSet::kAcceleration + j : j - 6;
        row2.emplace_back(toOut(p, psdQuantity(channel(p, ch).quantity), P(Eigen::Index(i), ch)));
      }
      c.rows.push_back(std::move(row2));
    }
    rec.tables.push_back(std::move(c));
  });
}

// ---- shock (half-sine and arbitrary) ---------------------------------------------------------------

struct Shock {
  std::string name;     ///< "half_sine" | "arbitrary"
  std::string title;
  Axis axis = Axis::Y;
  std::shared_ptr<BaseInput> input;
  std::vector<double> times;
  double end_time = 0.0;
  bool exact = true, cvode = true, srs = true;
  double input_dt = 0.0;  ///< uniform step of the input samples for its SRS
  std::string note;       ///< e.g. resampling remarks
};

ParamSchema shockSchema(bool pulse) {
  ParamSchema sc;
  sc.text("axis", "", {}, "input axis x, y or z");
  if (pulse) {
    sc.real("amplitude_g", std::nullopt, Quantity::AccelerationG, "peak base acceleration [G]");
    sc.real("duration_s", std::nullopt, Quantity::Time, "pulse duration [s]", 1e-9);
  } else {
    sc.path("file", "time history: two columns time [s], base acceleration");
    sc.text("acceleration_unit", "G", {"G", "m/s^2", "in/s^2"}, "unit of the file's acceleration column");
    sc.real("scale", 1.0, Quantity::Dimensionless, "multiplier applied to the acceleration column");
  }
  sc.real("end_time_s", std::nullopt, Quantity::Time, "end of the analysis [s] (default: input end + 10 periods of mode 1)");
  sc.real("output_step_s", std::nullopt, Quantity::Time, "time step of the recorded histories [s]", 1e-12);
  sc.text("solver", "both", {"exact", "cvode", "both"}, "exact modal solution, the time integrator, or both (cross-check)");
  sc.boolean("srs", true, "shock response spectra of the input and of the CG response");
  return sc;
}

void planShock(Plan& p, Settings& s, bool pulse) {
  const std::string name = pulse ? "half_sine" : "arbitrary";
  const Section sec = readSection(s, name, shockSchema(pulse), p.file.model.units);
  Shock sh;
  sh.name = name;
  sh.axis = sec.axis("axis");
  const std::string solver = sec.text("solver");
  sh.exact = solver != "cvode";
  sh.cvode = solver != "exact";
  sh.srs = sec.p.boolean("srs");
  const double f1 = p.system->modes().frequencyHz(0), f6 = p.system->modes().frequencyHz(5);
  const double g = p.file.model.units.gravitySI();
  std::ostringstream title;
  double default_step = 0.0;
  bool record_grid = false;
  if (pulse) {
    if (!sec.p.has("amplitude_g")) throw InputError("study: key 'half_sine.amplitude_g' is required (peak acceleration in G)");
    if (!sec.p.has("duration_s")) throw InputError("study: key 'half_sine.duration_s' is required (pulse duration in s)");
    const double A = sec.p.real("amplitude_g"), T = sec.p.real("duration_s");
    sh.input = std::make_shared<BaseInput>(BaseInput::halfSine(A, T));
    title << show(A / g) << " G, " << show(T) << " s half-sine pulse along " << axisName(sh.axis);
    default_step = std::min(T / 20.0, 1.0 / (20.0 * f6));
    sh.input_dt = T / 200.0;
  } else {
    if (!sec.p.has("file")) throw InputError("study: key 'arbitrary.file' is required (time history CSV)");
    const std::string unit = sec.text("acceleration_unit");
    const double factor =
        (unit == "G" ? g : unit == "m/s^2" ? 1.0 : Units(UnitSystem::US).factor(Quantity::Acceleration)) * sec.p.real("scale");
    const TimeHistory h = readTimeHistory(sec.text("file"), factor);
    sh.input = std::make_shared<BaseInput>(BaseInput::piecewiseLinear(h.time, h.accel, h.source));
    title << "time history " << h.source << " (" << h.time.size() << " samples, " << show(h.time.front()) << " .. "
          << show(h.time.back()) << " s, peak " << show(sh.input->peak() / g) << " G) along " << axisName(sh.axis);
    double dt = 0.0;
    if (sh.input->uniformSamples(dt)) {
      record_grid = true;
      default_step = dt;
      sh.input_dt = dt;
    } else {
      double dmin = h.time[1] - h.time[0];
      for (std::size_t i = 1; i + 1 < h.time.size(); ++i) dmin = std::min(dmin, h.time[i + 1] - h.time[i]);
      default_step = dmin;
      sh.input_dt = dmin;
      sh.note = "the record is not uniformly sampled: histories and the input SRS use a uniform step of " + show(dmin) + " s";
    }
  }
  sh.title = title.str();
  const double t_begin = std::min(0.0, sh.input->start());
  sh.end_time = sec.p.has("end_time_s") ? sec.p.real("end_time_s") : sh.input->end() + 10.0 / f1;
  if (!(sh.end_time > t_begin))
    throw InputError(sec.origin("end_time_s") + ": end_time_s = " + show(sh.end_time) + " s must come after the start " +
                     show(t_begin) + " s");
  const double step = sec.p.has("output_step_s") ? sec.p.real("output_step_s") : default_step;
  if (record_grid && !sec.p.has("output_step_s") && t_begin == sh.input->start()) {
    // the record's own samples, continued with the same step
    for (const auto& seg : sh.input->segments()) sh.times.push_back(seg.t0);
    sh.times.push_back(sh.input->end());
    for (double t = sh.input->end() + step; t < sh.end_time - 1e-9 * step; t += step) sh.times.push_back(t);
    if (sh.end_time > sh.times.back()) sh.times.push_back(sh.end_time);
    while (sh.times.size() > 1 && sh.times.back() > sh.end_time) sh.times.pop_back();
  } else {
    sh.times = uniformTimes(t_begin, sh.end_time, step);
  }
  if (sh.times.size() > 5000000) throw InputError(sec.origin("output_step_s") + ": more than 5e6 output times; increase the step");
  if (sh.cvode && !p.integrator && !p.dry_run) throw InputError("study [" + name + "] solver = " + solver + " needs a time integrator");

  p.analyses.push_back([&p, sh, g](RunRecord& rec, std::ostream& os) {
    const SixDofSystem& sys = *p.system;
    os << "Shock (" << sh.name << "): " << sh.title << ", from " << show(sh.times.front()) << " to "
       << show(sh.times.back()) << " s, " << sh.times.size() << " output times\n";
    if (!sh.note.empty()) {
      os << "  note: " << sh.note << "\n";
      rec.warnings.push_back(sh.name + ": " + sh.note);
    }
    struct Run {
      std::string solver;
      ResponseHistory h;
      std::vector<ChannelExtreme> ext;
      double ms = 0.0;
    };
    std::vector<Run> runs;
    std::unique_ptr<ExactTransient> exact;
    if (sh.exact) {
      const auto t0 = Clock::now();
      exact = std::make_unique<ExactTransient>(sys, sh.axis, *sh.input);
      Run r{"exact", exact->history(sh.times), {}, 0.0};
      // extremes need >= 20 samples per period of the highest mode; refine on a finer grid if not
      const double step_max = 1.0 / (20.0 * sys.dampedModes().maxRate() / kTwoPi);
      double coarse = 0.0;
      for (std::size_t i = 0; i + 1 < sh.times.size(); ++i) coarse = std::max(coarse, sh.times[i + 1] - sh.times[i]);
      r.ext = coarse <= step_max ? exact->extremes(r.h)
                                 : exact->extremes(exact->history(uniformTimes(sh.times.front(), sh.times.back(), step_max)));
      r.ms = msSince(t0);
      runs.push_back(std::move(r));
    }
    IntegrationReport rep;
    if (sh.cvode) {
      const auto t0 = Clock::now();
      Progress bar(sh.name + " (" + p.integrator_key + ")", sh.times.size());
      Run r{p.integrator_key, integrateTransient(sys, sh.axis, *sh.input, *p.integrator, sh.times, &rep, bar.callback()),
            {}, 0.0};
      bar.finish();
      r.ext = sampledExtremes(r.h);
      r.ms = msSince(t0);
      runs.push_back(std::move(r));
    }
    const std::string L = unitOf(p, Quantity::Length);
    ResultTable tr{sh.name + "_extremes", "Extremes at the CG: absolute acceleration and relative displacement",
                   {{"solver", ""}, {"axis", ""}, {"accel max", "G", 7}, {"at", "s", 5}, {"accel min", "G", 7}, {"at", "s", 5},
                    {"rel disp max", L, 7}, {"at", "s", 5}, {"rel disp min", L, 7}, {"at", "s", 5}},
                   {}};
    ResultTable rr{sh.name + "_extremes_rotation", "Extremes at the CG: angular acceleration and relative rotation",
                   {{"solver", ""}, {"axis", ""}, {"ang accel max", "rad/s^2", 6}, {"at", "s", 5}, {"ang accel min", "rad/s^2", 6},
                    {"at", "s", 5}, {"rel rot max", "rad", 6}, {"at", "s", 5}, {"rel rot min", "rad", 6}, {"at", "s", 5}},
                   {}};
    ResultTable ir{sh.name + "_isolator_extremes", "Isolator deflection extremes (sway space)",
                   {{"solver", ""}, {"isolator", ""}, {"axis", ""}, {"max", L, 6}, {"at", "s", 5}, {"min", L, 6}, {"at", "s", 5}},
                   {}};
    const auto& dof = dofNames();
    for (const auto& r : runs) {
      for (int j = 0; j < 6; ++j) {
        const ChannelExtreme& a = r.ext[std::size_t(ChannelSet::kAcceleration + j)];
        const ChannelExtreme& d = r.ext[std::size_t(j)];
        const Quantity qa = channel(p, ChannelSet::kAcceleration + j).quantity, qd = channel(p, j).quantity;
        std::vector<Cell> row{r.solver, std::string(dof[std::size_t(j)]), toOut(p, qa, a.max), a.t_max, toOut(p, qa, a.min),
                              a.t_min, toOut(p, qd, d.max), d.t_max, toOut(p, qd, d.min), d.t_min};
        (j < 3 ? tr : rr).rows.push_back(std::move(row));
      }
      const auto& m = sys.model();
      for (std::size_t i = 0; i < m.isolators.size(); ++i)
        for (int a = 0; a < 3; ++a) {
          const ChannelExtreme& e = r.ext[std::size_t(ChannelSet::kIsolators + 3 * int(i) + a)];
          ir.rows.push_back({r.solver, m.isolators[i].name, std::string(1, "xyz"[a]), toOut(p, Quantity::Length, e.max), e.t_max,
                             toOut(p, Quantity::Length, e.min), e.t_min});
        }
    }
    emit(rec, os, std::move(tr));
    emit(rec, os, std::move(rr));
    emit(rec, os, std::move(ir));
    for (const auto& r : runs) {
      os << "  " << r.solver << ": " << std::fixed << std::setprecision(2) << r.ms << " ms" << std::defaultfloat;
      if (r.solver == "exact") os << " (closed form per segment; extremes refined on the derivative, not sampled)";
      else
        os << " (" << rep.steps << " steps, " << rep.rhs_evaluations << " right-hand sides, " << rep.jacobian_evaluations
           << " Jacobians, " << rep.error_test_failures << " rejected steps, " << rep.restarts
           << " restart(s) at breakpoints; extremes are the largest samples)";
      os << "\n";
    }
    rec.evaluations[sh.name + "_extremes"] += long(rep.rhs_evaluations);
    if (runs.size() == 2) {
      ResultTable x{sh.name + "_cross_check", "Cross-check: largest |" + runs[1].solver + " - exact| over the history, relative to the peak",
                    {{"response", ""}, {"difference", "-", 3}}, {}};
      const char* names[3] = {"CG acceleration (x, y, z, rx, ry, rz)", "CG relative displacement and rotation",
                              "isolator deflections"};
      for (int kind = 0; kind < 3; ++kind) {
        double worst = 0.0;
        for (int c = 0; c < sys.channels().size(); ++c) {
          const bool in = kind == 0 ? (c >= 6 && c < 12) : kind == 1 ? c < 6 : c >= 12;
          if (!in) continue;
          const double scale = runs[0].h.values.col(c).cwiseAbs().maxCoeff();
          if (scale == 0.0) continue;
          worst = std::max(worst, (runs[1].h.values.col(c) - runs[0].h.values.col(c)).cwiseAbs().maxCoeff() / scale);
        }
        x.rows.push_back({std::string(names[kind]), worst});
      }
      emit(rec, os, std::move(x));
    }
    os << "\n";
    // histories (CSV only: they can be long)
    if (p.write_histories) {
      for (const auto& r : runs) {
        ResultTable h{sh.name + "_history" + (r.solver == "exact" ? std::string("") : "_" + r.solver),
                      "Time history (" + r.solver + ")", {{"time", "s"}, {"base accel", "G"}}, {}};
        for (auto& c : cgColumns(p)) h.columns.push_back(c);
        for (std::size_t i = 0; i < r.h.time.size(); ++i) {
          std::vector<Cell> row{r.h.time[i], (*sh.input)(r.h.time[i]) / g};
          appendCg(p, r.h.values.row(Eigen::Index(i)).transpose(), row);
          h.rows.push_back(std::move(row));
        }
        fs::create_directories(p.output_dir);
        writeCsv(h, (fs::path(p.output_dir) / (h.name + ".csv")).string());
        p.csv_only.push_back(h.name + ".csv");
      }
    }
    if (!sh.srs) return;
    // SRS of the input and of the CG acceleration
    const auto freqs = srsFrequencies(p.srs_f_min, p.srs_f_max, p.srs_ppo);
    const double zeta = 0.5 / p.srs_q;
    const double t0 = sh.times.front(), t1 = sh.times.back();
    const double in_dt = std::min(sh.input_dt, 1.0 / (10.0 * p.srs_f_max));
    const std::size_t n_in = std::size_t(std::floor((sh.input->end() - t0) / in_dt + 1e-9)) + 1;
    const SrsResult srs_in = shockResponseSpectrum(sh.input->sample(t0, in_dt, n_in), in_dt, freqs, zeta);
    // response: the exact solution on a fine uniform grid, else the integrator's history
    std::vector<std::vector<double>> resp(3);
    double rdt = 0.0;
    if (exact) {
      rdt = std::min(1.0 / (10.0 * p.srs_f_max), (sh.times[1] - sh.times[0]));
      const ResponseHistory hf = exact->history(uniformTimes(t0, t1, rdt));
      for (int a = 0; a < 3; ++a)
        for (Eigen::Index i = 0; i + 1 < hf.values.rows(); ++i) resp[std::size_t(a)].push_back(hf.values(i, ChannelSet::kAcceleration + a));
    } else {
      const ResponseHistory& h = runs.back().h;
      rdt = h.time[1] - h.time[0];
      for (int a = 0; a < 3; ++a)
        for (Eigen::Index i = 0; i + 1 < h.values.rows(); ++i) resp[std::size_t(a)].push_back(h.values(i, ChannelSet::kAcceleration + a));
      if (rdt > 1.0 / (10.0 * p.srs_f_max)) {
        const std::string w = sh.name + ": the response SRS above " + show(0.1 / rdt) +
                              " Hz is under-sampled (output step " + show(rdt) + " s); use solver = exact or a smaller output_step_s";
        os << "  warning: " << w << "\n";
        rec.warnings.push_back(w);
      }
    }
    ResultTable st{sh.name + "_srs",
                   "Shock response spectra (absolute acceleration, Q = " + show(p.srs_q) + ", Smallwood ramp invariant)",
                   {{"frequency", "Hz", 6}, {"input +", "G", 5}, {"input -", "G", 5}, {"input maximax", "G", 5}},
                   {}};
    std::vector<SrsResult> out;
    for (int a = 0; a < 3; ++a) {
      out.push_back(shockResponseSpectrum(resp[std::size_t(a)], rdt, freqs, zeta));
      st.columns.push_back({std::string("CG ") + "xyz"[a] + " maximax", "G", 5});
    }
    for (std::size_t i = 0; i < freqs.size(); ++i) {
      std::vector<Cell> row{freqs[i], srs_in.positive[i] / g, srs_in.negative[i] / g, srs_in.maximax[i] / g};
      for (int a = 0; a < 3; ++a) row.emplace_back(out[std::size_t(a)].maximax[i] / g);
      st.rows.push_back(std::move(row));
    }
    auto peakOf = [&](const std::vector<double>& v, double& f) {
      std::size_t k = std::size_t(std::max_element(v.begin(), v.end()) - v.begin());
      f = freqs[k];
      return v[k];
    };
    double fi = 0.0, fr = 0.0;
    const double pi_ = peakOf(srs_in.maximax, fi), pr = peakOf(out[std::size_t(int(sh.axis))].maximax, fr);
    os << "  SRS (Q = " << show(p.srs_q) << ", " << freqs.size() << " frequencies " << show(freqs.front()) << " .. "
       << show(freqs.back()) << " Hz, " << sh.name << "_srs.csv): input peak " << show(pi_ / g, 5) << " G at "
       << show(fi, 5) << " Hz; CG " << axisName(sh.axis) << " response peak " << show(pr / g, 5) << " G at " << show(fr, 5)
       << " Hz\n\n";
    rec.tables.push_back(std::move(st));
  });
}

// ---- static ---------------------------------------------------------------------------------------

void planStatic(Plan& p, Settings& s) {
  ParamSchema sc;
  sc.text("acceleration_g", "", {}, "steady acceleration x, y, z [G] (load-factor convention)");
  const Section sec = readSection(s, "static", sc, p.file.model.units);
  sec.required("acceleration_g", "three numbers: x, y, z in G");
  const auto ag = sec.numbers("acceleration_g");
  if (ag.size() != 3)
    throw InputError(sec.origin("acceleration_g") + ": expected three numbers (x, y, z in G); " + std::to_string(ag.size()) + " given");
  const double g = p.file.model.units.gravitySI();
  const Vector3d acc = Vector3d(ag[0], ag[1], ag[2]) * g;
  p.analyses.push_back([&p, acc, g](RunRecord& rec, std::ostream& os) {
    const StaticResult r = staticAcceleration(*p.system, acc);
    std::ostringstream title;
    title << "Rigid-body acceleration (" << show(acc[0] / g) << ", " << show(acc[1] / g) << ", " << show(acc[2] / g)
          << ") G: CG displacement and rotation";
    const std::string L = unitOf(p, Quantity::Length);
    ResultTable t{"static", title.str(), {{"axis", ""}, {"displacement", L, 6}, {"rotation", "rad", 6}}, {}};
    for (int j = 0; j < 3; ++j)
      t.rows.push_back({std::string(1, "xyz"[j]), toOut(p, Quantity::Length, r.displacement[j]), r.displacement[3 + j]});
    emit(rec, os, std::move(t));
    const std::string F = unitOf(p, Quantity::Force);
    ResultTable it{"static_isolators", "Isolator deflection and force on the body",
                   {{"isolator", ""}, {"deflection x", L, 6}, {"deflection y", L, 6}, {"deflection z", L, 6},
                    {"force x", F, 6}, {"force y", F, 6}, {"force z", F, 6}},
                   {}};
    const auto& m = p.system->model();
    for (std::size_t i = 0; i < m.isolators.size(); ++i) {
      std::vector<Cell> row{m.isolators[i].name};
      for (int a = 0; a < 3; ++a) row.emplace_back(toOut(p, Quantity::Length, r.isolator_deflection[i][a]));
      for (int a = 0; a < 3; ++a) row.emplace_back(toOut(p, Quantity::Force, r.isolator_force[i][a]));
      it.rows.push_back(std::move(row));
    }
    emit(rec, os, std::move(it));
  });
}

// ---- damping override -----------------------------------------------------------------------------

void applyDampingOverride(Plan& p, Settings& s) {
  int given = 0;
  for (const char* k : {"damping.ratio", "damping.ratios", "damping.q", "damping.qs"}) given += s.has(k) ? 1 : 0;
  if (given == 0) return;
  if (given > 1) throw InputError("study [damping]: give one of ratio, ratios, q, qs");
  ModalDampingSpec d;
  if (s.has("damping.ratio")) d.ratios = {s.real("damping.ratio", 0.0)};
  if (s.has("damping.q")) d.ratios = {0.5 / s.real("damping.q", 1.0)};
  if (s.has("damping.ratios")) d.ratios = s.reals("damping.ratios", {});
  if (s.has("damping.qs"))
    for (double q : s.reals("damping.qs", {})) d.ratios.push_back(0.5 / q);
  d.origin = "study [damping]";
  p.file.model.modal_damping = d;
}

}  // namespace

RunRecord runIsolatorStudy(const Registry& registry, const RunOptions& opt, std::ostream& os) {
  Plan p;
  p.output_dir = opt.output_dir;
  p.file = readIsolatedMassFile(opt.model_path);
  Settings s;
  for (const auto& e : p.file.study) s.set(e.key, e.value, e.origin, e.base_dir);
  std::string study = opt.study_path;
  if (study.empty()) {
    const fs::path beside = fs::path(opt.model_path).parent_path() / "study.ini";
    if (fs::exists(beside)) study = beside.string();
  }
  if (!study.empty()) s.loadIni(study);
  for (const auto& o : opt.overrides) s.applyOverride(o);

  const std::string units_name = opt.output_units.empty() ? s.text("analysis.units", "") : opt.output_units;
  if (!opt.output_units.empty()) s.text("analysis.units", "");  // mark read
  const Units& mu = p.file.model.units;
  p.out = units_name.empty() ? mu : Units(Units::parse(units_name), mu.gravitySI());

  applyDampingOverride(p, s);
  p.system = std::make_unique<SixDofSystem>(p.file.model);

  const auto runs = s.words("analysis.run", {"modes"});
  bool shock_cvode = false;
  for (const auto& r : runs) {
    bool ok = false;
    for (const char* a : kAnalyses) ok = ok || r == a;
    if (!ok) {
      std::string valid;
      for (const char* a : kAnalyses) valid += (valid.empty() ? "" : ", ") + std::string(a);
      throw InputError("study: analysis.run entry '" + r + "' is unknown; valid: " + valid);
    }
    if (r == "half_sine" || r == "arbitrary") {
      const std::string solver = s.text(r + ".solver", "both");
      shock_cvode = shock_cvode || solver == "cvode" || solver == "both";
    }
  }
  auto hasSection = [&](const std::string& name) {
    for (const auto& [k, v] : s.values())
      if (k.compare(0, name.size() + 1, name + ".") == 0) return true;
    return false;
  };
  RunRecord rec;
  if (shock_cvode || hasSection("integrator")) {
    p.integrator_key = s.text("integrator.method", "cvode");
    p.integrator_params = s.section("integrator", {"method"});
    p.integrator = registry.make<TimeIntegrator>(p.integrator_key, p.integrator_params, mu, "study [integrator]");
    std::string d = registry.info<TimeIntegrator>(p.integrator_key).key;
    for (const auto& [k, v] : p.integrator_params) d += " " + k + "=" + v.text;
    rec.plugins["integrator"] = d + "  (" + registry.info<TimeIntegrator>(p.integrator_key).source + ")";
  }
  {
    ParamSchema sc;
    sc.real("f_min_hz", 10.0, Quantity::Frequency, "lowest SRS natural frequency", 1e-6);
    sc.real("f_max_hz", 2000.0, Quantity::Frequency, "highest SRS natural frequency", 1e-6);
    sc.integer("points_per_octave", 6, "SRS frequencies per octave", 1, 96);
    sc.real("q", 10.0, Quantity::Dimensionless, "amplification Q = 1/(2 zeta) of the SRS oscillators", 0.5000001, 1e6);
    const Section srs = readSection(s, "srs", sc, mu);
    p.srs_f_min = srs.p.real("f_min_hz");
    p.srs_f_max = srs.p.real("f_max_hz");
    p.srs_ppo = int(srs.p.integer("points_per_octave"));
    p.srs_q = srs.p.real("q");
    srsFrequencies(p.srs_f_min, p.srs_f_max, p.srs_ppo);  // validate now
    p.write_histories = s.boolean("output.histories", true);
  }
  auto plan = [&](const std::string& r) {
    if (r == "modes") planModes(p);
    else if (r == "transmissibility") planTransmissibility(p, s);
    else if (r == "sine") planSine(p, s);
    else if (r == "random") planRandom(p, s);
    else if (r == "half_sine") planShock(p, s, true);
    else if (r == "arbitrary") planShock(p, s, false);
    else if (r == "static") planStatic(p, s);
  };
  for (const auto& r : runs) plan(r);
  // settings of analyses that are not run are still checked (typos never pass), then dropped
  for (const char* a : kAnalyses) {
    if (std::find(runs.begin(), runs.end(), a) != runs.end() || !hasSection(a)) continue;
    const std::size_t n = p.analyses.size();
    p.dry_run = true;
    try {
      plan(a);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + " (in the settings of '" + a + "', which is not in analysis.run)");
    }
    p.dry_run = false;
    p.analyses.resize(n);
  }
  s.checkAllUsed();

  rec.info["whirl_version"] = WHIRL_VERSION;
  rec.info["model"] = p.file.model.name;
  rec.info["model_kind"] = "isolated_mass";
  rec.info["model_file"] = opt.model_path;
  rec.info["study_file"] = study;
  rec.info["model_units"] = Units::name(mu.system());
  rec.info["output_units"] = Units::name(p.out.system());
  rec.info["gravity"] = show(p.out.fromSI(Quantity::Acceleration, mu.gravitySI()), 10) + " " + p.out.label(Quantity::Acceleration);
  rec.settings = s.values();
  for (const auto& w : p.file.model.warnings) rec.warnings.push_back(w);
  if (opt.validate_only) return rec;

  os << "Whirl " << WHIRL_VERSION << "\n";
  printModel(p, study, os);
  for (const auto& [role, text] : rec.plugins) os << "  " << role << ": " << text << "\n";
  os << "\n";
  {
    ResultTable iso = isolatorTable(p);
    printTable(iso, os);
    os << "\n";
    rec.tables.push_back(std::move(iso));
  }
  const auto started = Clock::now();
  for (auto& run : p.analyses) run(rec, os);
  rec.analysis_seconds = msSince(started) * 1e-3;

  fs::create_directories(opt.output_dir);
  for (const auto& t : rec.tables) writeCsv(t, (fs::path(opt.output_dir) / (t.name + ".csv")).string());
  writeJson(rec, (fs::path(opt.output_dir) / "results.json").string());
  os << "Results written to " << opt.output_dir << "/ (";
  for (std::size_t i = 0; i < rec.tables.size(); ++i) os << (i ? ", " : "") << rec.tables[i].name << ".csv";
  for (const auto& f : p.csv_only) os << ", " << f;
  os << ", results.json)\n";
  return rec;
}

}  // namespace whirl::app
