// The frequency-domain analyses of the isolated mass: `transmissibility` (base acceleration to
// the CG response, per input axis, with its peaks), `sine` (steady response to a sine base
// input) and `random` (RMS response to a base PSD, and the response PSDs).
#include <chrono>
#include <cmath>
#include <memory>

#include "../figures/IsolatorFigures.hpp"
#include "Analyses.hpp"
#include "Support.hpp"
#include "whirl/isolator/BasePsd.hpp"
#include "whirl/isolator/RandomResponse.hpp"
#include "whirl/isolator/ShockSpectrum.hpp"
#include "whirl/isolator/SineResponse.hpp"
#include "whirl/isolator/TimeHistoryReader.hpp"
#include "whirl/isolator/Transmissibility.hpp"
#include "whirl/isolator/analyses/IsolatorTables.hpp"

namespace whirl {

using namespace isolator::analyses;

const TableSpecPtr& tables::transmissibility::curve() {
  static const TableSpecPtr t = [] {
    std::vector<ColumnSpec> c{keyColumn("frequency", ColumnUnit::fixed("Hz"))};
    for (auto& x : cgColumns("", [](Quantity q) { return ColumnUnit::of(q, "/G"); })) c.push_back(std::move(x));
    return declareTable("transmissibility_{axis}", "Transmissibility, base acceleration along {axis}", std::move(c),
                        TableOutput::Files);
  }();
  return t;
}
const TableSpecPtr& tables::transmissibility::peaks() {
  static const TableSpecPtr t = declareTable(
      "transmissibility_peaks", "Transmissibility peaks over the grid (acceleration G/G, relative displacement per G)",
      {keyColumn("input"), keyColumn("response"), valueColumn("peak", ColumnUnit::fixed(""), 6, true), infoColumn("unit"),
       valueColumn("at", ColumnUnit::fixed("Hz"), 6, true)},
      TableOutput::Report, CompareRows::Rows);
  return t;
}
const TableSpecPtr& tables::sine::response() {
  static const TableSpecPtr t = [] {
    std::vector<ColumnSpec> c{keyColumn("frequency", ColumnUnit::fixed("Hz"), 6)};
    for (auto& x : cgColumns("", [](Quantity q) { return ColumnUnit::of(q); })) c.push_back(std::move(x));
    return declareTable("sine", "Steady sine base input {amplitude} G along {axis}: response amplitudes at the CG", std::move(c));
  }();
  return t;
}
const TableSpecPtr& tables::sine::isolators() {
  static const TableSpecPtr t =
      isolatorValueSpec("sine_isolators_{frequency}", "Isolator deflection amplitudes at {frequency} Hz", "deflection");
  return t;
}
const TableSpecPtr& tables::random::rms() {
  static const TableSpecPtr t = [] {
    std::vector<ColumnSpec> c{valueColumn("input", ColumnUnit::fixed("GRMS"), 6)};
    for (auto& x : cgColumns(" rms", [](Quantity q) { return ColumnUnit::of(q); })) c.push_back(std::move(x));
    return declareTable("random", "Random base input along {axis}: {points}-point PSD {fmin} .. {fmax} Hz, {grms} GRMS; "
                                  "RMS response at the CG",
                        std::move(c));
  }();
  return t;
}
const TableSpecPtr& tables::random::isolators() {
  static const TableSpecPtr t = isolatorValueSpec("random_isolators", "RMS isolator deflection", "deflection rms");
  return t;
}
const TableSpecPtr& tables::random::psd() {
  static const TableSpecPtr t = [] {
    std::vector<ColumnSpec> c{keyColumn("frequency", ColumnUnit::fixed("Hz")), valueColumn("input", ColumnUnit::fixed("G^2/Hz"))};
    for (auto& x : cgColumns("", [](Quantity q) { return ColumnUnit::of(isolator::psdQuantity(q)); })) c.push_back(std::move(x));
    return declareTable("random_psd", "Response PSD at the CG", std::move(c), TableOutput::Files);
  }();
  return t;
}

namespace isolator::analyses {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string originOf(const ParamSet& p, const std::string& sec, const std::string& key) {
  return p.given(key) ? p.origin(key) : "study: key '" + sec + "." + key + "'";
}

class Transmissibility final : public Analysis {
 public:
  explicit Transmissibility(const ParamSet& p) {
    const double f0 = p.real("f_start_hz"), f1 = p.real("f_end_hz");
    if (!(f1 > f0))
      throw InputError(originOf(p, "transmissibility", "f_end_hz") + ": f_end_hz = " + significant(f1) +
                       " Hz must exceed f_start_hz = " + significant(f0) + " Hz");
    const long n = p.integer("points");
    const bool log = p.text("spacing") == "log";
    for (long k = 0; k < n; ++k) {
      const double s = double(k) / double(n - 1);
      freqs_.push_back(log ? f0 * std::pow(f1 / f0, s) : f0 + (f1 - f0) * s);
    }
    for (const auto& a : p.words("axes")) axes_.push_back(parseAxis(a, originOf(p, "transmissibility", "axes")));
    if (axes_.empty())
      throw InputError(originOf(p, "transmissibility", "axes") + " is empty; valid: a list of x, y, z");
  }
  void prepare(AnalysisSystem& system, const std::string&) override { system.as<IsolatedMassSystem>("transmissibility"); }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& iso = system.as<IsolatedMassSystem>("transmissibility");
    const SixDofSystem& sys = iso.system();
    const Units& u = iso.outputUnits();
    const auto t0 = Clock::now();
    Results rec;
    Table peaksT = makeTable(tables::transmissibility::peaks(), u);
    const double g = sys.model().units.gravitySI();
    for (Axis a : axes_) {
      const FrequencyResponseTable t = transmissibility(sys, a, freqs_);
      Table csv = makeTable(tables::transmissibility::curve(), u, {{"axis", axisName(a)}});
      for (std::size_t i = 0; i < freqs_.size(); ++i) {
        std::vector<Cell> row{freqs_[i]};
        for (int j = 0; j < 12; ++j) {
          const int ch = cgChannel(j);
          const Quantity q = cgQuantity(ch);
          const double mag = std::abs(t.values(Eigen::Index(i), ch));
          row.emplace_back(q == Quantity::AccelerationG ? mag : toOut(u, q, mag * g));
        }
        csv.rows.push_back(std::move(row));
      }
      const auto pk = peaks(t);
      for (int j = 0; j < 12; ++j) {
        const int ch = cgChannel(j);
        const Quantity q = cgQuantity(ch);
        const double m = pk[std::size_t(ch)].magnitude;
        if (m == 0.0) continue;  // zero by symmetry (decoupled DOFs)
        const bool isAcc = q == Quantity::AccelerationG;
        peaksT.rows.push_back({std::string(axisName(a)), cgName(ch), isAcc ? m : toOut(u, q, m * g),
                               isAcc ? std::string("G/G") : u.label(q) + "/G", pk[std::size_t(ch)].frequency_hz});
      }
      rec.add(std::move(csv));
    }
    rec.add(std::move(peaksT));
    rec.line("  (" + std::to_string(freqs_.size()) + " frequencies from " + significant(freqs_.front()) + " to " +
             significant(freqs_.back()) + " Hz per input axis; curves in transmissibility_<axis>.csv; " +
             fixed(msSince(t0), 2) + " ms)");
    rec.line("");
    return rec;
  }

 private:
  std::vector<double> freqs_;
  std::vector<Axis> axes_;
};

class Sine final : public Analysis {
 public:
  explicit Sine(const ParamSet& p) : axis_(requiredAxis(p, "sine")), amp_(p.real("amplitude_g")) {
    if (!p.has("frequency_hz"))
      throw InputError("study: key 'sine.frequency_hz' is required (a list of excitation frequencies in Hz)");
    freqs_ = p.reals("frequency_hz");
    for (double f : freqs_)
      if (!(f > 0.0))
        throw InputError(originOf(p, "sine", "frequency_hz") + ": frequency " + significant(f) + " Hz must be positive");
  }
  void prepare(AnalysisSystem& system, const std::string&) override { system.as<IsolatedMassSystem>("sine"); }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& iso = system.as<IsolatedMassSystem>("sine");
    const Units& u = iso.outputUnits();
    const double g = iso.model().units.gravitySI();
    Table t = makeTable(tables::sine::response(), u, {{"amplitude", significant(amp_ / g)}, {"axis", axisName(axis_)}});
    std::vector<Table> isolators;
    for (double f : freqs_) {
      const SineResult r = sineResponse(iso.system(), axis_, amp_, f);
      std::vector<Cell> row{f};
      appendCg(u, r.response, row);
      t.rows.push_back(std::move(row));
      isolators.push_back(isolatorValues(iso, tables::sine::isolators(), r.response, {{"frequency", significant(f)}}));
    }
    Results rec;
    rec.add(std::move(t));
    rec.line("");
    for (auto& i : isolators) {
      rec.add(std::move(i));
      rec.line("");
    }
    return rec;
  }

 private:
  Axis axis_;
  double amp_;
  std::vector<double> freqs_;
};

class Random final : public Analysis {
 public:
  explicit Random(const ParamSet& p) : axis_(requiredAxis(p, "random")) {
    const bool inline_psd = p.has("psd");
    if (inline_psd == p.has("psd_file"))
      throw InputError("study [random]: give the base PSD either as 'psd' (pairs of Hz, G^2/Hz) or as 'psd_file'");
    if (inline_psd) {
      const auto& n = p.reals("psd");
      origin_ = originOf(p, "random", "psd");
      if (n.size() % 2 != 0 || n.size() < 4)
        throw InputError(origin_ + ": expected pairs (frequency [Hz], PSD [G^2/Hz]), at least two; " + std::to_string(n.size()) +
                         " numbers given");
      for (std::size_t i = 0; i < n.size(); i += 2) {
        f_.push_back(n[i]);
        v_.push_back(n[i + 1]);
      }
    } else {
      const std::string file = p.text("psd_file");
      const TimeHistory h = readTwoColumnTable(file, "frequency [Hz]", "PSD [G^2/Hz]");
      origin_ = file;
      f_ = h.time;
      v_ = h.accel;
    }
    opt_.relative_tolerance = p.real("tolerance");
    ppo_ = int(p.integer("points_per_octave"));
  }

  void prepare(AnalysisSystem& system, const std::string&) override {
    const auto& iso = system.as<IsolatedMassSystem>("random");
    const double g = iso.model().units.gravitySI();
    std::vector<double> v = v_;
    for (auto& x : v) x *= g * g;
    psd_ = std::make_shared<BasePsd>(f_, v, origin_);
  }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& iso = system.as<IsolatedMassSystem>("random");
    const SixDofSystem& sys = iso.system();
    const Units& u = iso.outputUnits();
    const double g = iso.model().units.gravitySI();
    const auto t0 = Clock::now();
    const RandomResult r = randomResponse(sys, axis_, *psd_, opt_);
    const double ms = msSince(t0);
    Table t = makeTable(tables::random::rms(), u,
                        {{"axis", axisName(axis_)}, {"points", std::to_string(psd_->frequencies().size())},
                         {"fmin", significant(psd_->fmin())}, {"fmax", significant(psd_->fmax())},
                         {"grms", significant(r.input_rms / g, 5)}});
    std::vector<Cell> row{r.input_rms / g};
    appendCg(u, r.rms, row);
    t.rows.push_back(std::move(row));
    Results rec;
    rec.add(std::move(t));
    rec.line("  (adaptive Gauss-Kronrod in ln f split at the table points and modal half-power points: " +
             std::to_string(r.intervals) + " intervals, " + std::to_string(r.evaluations) +
             " evaluations, estimated relative error " + significant(r.error_estimate, 2) + "; " + fixed(ms, 2) + " ms)");
    rec.line("");
    rec.add(isolatorValues(iso, tables::random::isolators(), r.rms));
    rec.line("");
    // response PSD curves
    std::vector<double> fr = srsFrequencies(psd_->fmin(), psd_->fmax(), ppo_);
    if (fr.back() < psd_->fmax() * (1.0 - 1e-12)) fr.push_back(psd_->fmax());
    const Eigen::MatrixXd P = responsePsd(sys, axis_, *psd_, fr);
    Table c = makeTable(tables::random::psd(), u);
    for (std::size_t i = 0; i < fr.size(); ++i) {
      std::vector<Cell> row2{fr[i], (*psd_)(fr[i]) / (g * g)};
      for (int j = 0; j < 12; ++j) {
        const int ch = cgChannel(j);
        row2.emplace_back(toOut(u, psdQuantity(cgQuantity(ch)), P(Eigen::Index(i), ch)));
      }
      c.rows.push_back(std::move(row2));
    }
    rec.add(std::move(c));
    return rec;
  }

 private:
  Axis axis_;
  std::vector<double> f_, v_;
  std::string origin_;
  RandomOptions opt_;
  int ppo_ = 24;
  std::shared_ptr<BasePsd> psd_;
};

}  // namespace

AnalysisInfo transmissibilityInfo() {
  AnalysisInfo a;
  a.key = "transmissibility";
  a.description = "transmissibility from base acceleration to the CG response, per input axis, with its peaks";
  a.system = "isolated_mass";
  a.schema.words("axes", std::vector<std::string>{"x", "y", "z"}, {}, "input axes (list of x, y, z)");
  a.schema.real("f_start_hz", 1.0, Quantity::Frequency, "first frequency", 1e-9);
  a.schema.real("f_end_hz", 2000.0, Quantity::Frequency, "last frequency", 1e-9);
  a.schema.integer("points", 1000, "number of frequencies", 2, 10000000);
  a.schema.text("spacing", "log", {"log", "linear"}, "frequency spacing");
  a.tables = {tables::transmissibility::curve(), tables::transmissibility::peaks()};
  a.figures = isolator_figures::transmissibilityFigures;
  return a;
}

AnalysisInfo sineInfo() {
  AnalysisInfo a;
  a.key = "sine";
  a.description = "steady response to a sine base acceleration at given frequencies";
  a.system = "isolated_mass";
  a.schema.text("axis", "", {}, "input axis x, y or z (required)");
  a.schema.real("amplitude_g", 1.0, Quantity::AccelerationG, "base acceleration amplitude (peak) [G]");
  a.schema.reals("frequency_hz", std::nullopt, Quantity::Dimensionless, "excitation frequencies [Hz] (list, required)");
  a.tables = {tables::sine::response(), tables::sine::isolators()};
  return a;
}

AnalysisInfo randomInfo() {
  AnalysisInfo a;
  a.key = "random";
  a.description = "RMS response to a random base acceleration (PSD), and the response PSDs";
  a.system = "isolated_mass";
  a.schema.text("axis", "", {}, "input axis x, y or z (required)");
  a.schema.reals("psd", std::nullopt, Quantity::Dimensionless, "base PSD as (frequency [Hz], PSD [G^2/Hz]) pairs");
  a.schema.path("psd_file", "base PSD table file: two columns frequency [Hz], PSD [G^2/Hz]");
  a.schema.real("tolerance", 1e-10, Quantity::Dimensionless, "relative accuracy of every mean square", 1e-14, 1e-3);
  a.schema.integer("points_per_octave", 24, "frequency resolution of the response PSD curves (random_psd.csv)", 1, 96);
  a.tables = {tables::random::rms(), tables::random::isolators(), tables::random::psd()};
  a.figures = isolator_figures::randomFigures;
  return a;
}

std::unique_ptr<Analysis> makeTransmissibility(const ParamSet& p) { return std::make_unique<Transmissibility>(p); }
std::unique_ptr<Analysis> makeSine(const ParamSet& p) { return std::make_unique<Sine>(p); }
std::unique_ptr<Analysis> makeRandom(const ParamSet& p) { return std::make_unique<Random>(p); }

}  // namespace isolator::analyses

}  // namespace whirl
