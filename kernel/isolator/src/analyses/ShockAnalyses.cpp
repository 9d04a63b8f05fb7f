// The shock analyses of the isolated mass: `half_sine` (a half-sine base pulse) and `arbitrary`
// (a measured base acceleration history): the exact modal solution and/or the time integrator,
// the extremes at the CG and at the isolators, their cross-check, the time histories and the
// shock response spectra of the input and of the CG response. (~480 lines with the memory estimate of issue 17: the two analyses
// share every table and step but their input; one file keeps them from drifting apart.)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "../figures/IsolatorFigures.hpp"
#include "Analyses.hpp"
#include "Support.hpp"
#include "whirl/isolator/BaseInput.hpp"
#include "whirl/isolator/ExactTransient.hpp"
#include "whirl/isolator/IsolatorOde.hpp"
#include "whirl/isolator/ShockSpectrum.hpp"
#include "whirl/isolator/TimeHistoryReader.hpp"
#include "whirl/isolator/analyses/IsolatorTables.hpp"

namespace whirl {

using namespace isolator::analyses;

namespace {

/// Most memory the samples of one shock run may take (histories of every solver, the refined
/// grid of the extremes, the SRS's input and response samples, the history tables), estimated
/// in prepare before anything is allocated (docs/user-guide.md, "Limits and input errors").
constexpr double kMaxShockBytes = 1e9;

/// "1.23 GB" / "456 MB"
std::string bytesText(double b) { return b >= 1e9 ? significant(b / 1e9, 3) + " GB" : significant(b / 1e6, 3) + " MB"; }

tables::shock::Specs shockSpecs(const std::string& name) {
  const ColumnUnit L = ColumnUnit::of(Quantity::Length), G = ColumnUnit::fixed("G"), s = ColumnUnit::fixed("s");
  tables::shock::Specs sp;
  sp.extremes = declareTable(name + "_extremes", "Extremes at the CG: absolute acceleration and relative displacement",
                             {methodColumn("solver"), keyColumn("axis"), valueColumn("accel max", G, 7, true),
                              infoColumn("at", s, 5), valueColumn("accel min", G, 7, true), infoColumn("at", s, 5),
                              valueColumn("rel disp max", L, 7, true), infoColumn("at", s, 5),
                              valueColumn("rel disp min", L, 7, true), infoColumn("at", s, 5)},
                             TableOutput::Report, CompareRows::Rows);
  const ColumnUnit aa = ColumnUnit::fixed("rad/s^2"), rad = ColumnUnit::fixed("rad");
  sp.rotation = declareTable(name + "_extremes_rotation", "Extremes at the CG: angular acceleration and relative rotation",
                             {methodColumn("solver"), keyColumn("axis"), valueColumn("ang accel max", aa, 6, true),
                              infoColumn("at", s, 5), valueColumn("ang accel min", aa, 6, true), infoColumn("at", s, 5),
                              valueColumn("rel rot max", rad, 6, true), infoColumn("at", s, 5),
                              valueColumn("rel rot min", rad, 6, true), infoColumn("at", s, 5)},
                             TableOutput::Report, CompareRows::Rows);
  sp.isolators = declareTable(name + "_isolator_extremes", "Isolator deflection extremes (sway space)",
                              {methodColumn("solver"), keyColumn("isolator"), keyColumn("axis"), valueColumn("max", L, 6, true),
                               infoColumn("at", s, 5), valueColumn("min", L, 6, true), infoColumn("at", s, 5)},
                              TableOutput::Report, CompareRows::Rows);
  sp.cross_check = declareTable(name + "_cross_check",
                                "Cross-check: largest |{solver} - exact| over the history, relative to the peak",
                                {keyColumn("response"), valueColumn("difference", ColumnUnit::fixed("-"), 3)});
  auto history = [&](const std::string& table, const std::string& title) {
    std::vector<ColumnSpec> c{keyColumn("time", s), valueColumn("base accel", G)};
    for (auto& x : cgColumns("", [](Quantity q) { return ColumnUnit::of(q); })) c.push_back(std::move(x));
    return declareTable(table, title, std::move(c), TableOutput::CsvOnly);
  };
  sp.history = history(name + "_history", "Time history (exact)");
  sp.history_solver = history(name + "_history_{solver}", "Time history ({solver})");
  sp.srs = declareTable(name + "_srs", "Shock response spectra (absolute acceleration, Q = {q}, Smallwood ramp invariant)",
                        {keyColumn("frequency", ColumnUnit::fixed("Hz"), 6), valueColumn("input +", G, 5),
                         valueColumn("input -", G, 5), valueColumn("input maximax", G, 5), valueColumn("CG x maximax", G, 5),
                         valueColumn("CG y maximax", G, 5), valueColumn("CG z maximax", G, 5)},
                        TableOutput::Files);
  return sp;
}

}  // namespace

const tables::shock::Specs& tables::shock::halfSine() {
  static const Specs s = shockSpecs("half_sine");
  return s;
}
const tables::shock::Specs& tables::shock::arbitrary() {
  static const Specs s = shockSpecs("arbitrary");
  return s;
}

namespace isolator::analyses {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

class Shock final : public Analysis {
 public:
  Shock(const ParamSet& p, bool pulse) : name_(pulse ? "half_sine" : "arbitrary"), pulse_(pulse), p_(p) {
    axis_ = requiredAxis(p, name_);
    const std::string& solver = p.text("solver");
    exact_ = solver != "cvode";
    cvode_ = solver != "exact";
    srs_ = p.boolean("srs");
    if (pulse) {
      if (!p.has("amplitude_g")) throw InputError("study: key 'half_sine.amplitude_g' is required (peak acceleration in G)");
      if (!p.has("duration_s")) throw InputError("study: key 'half_sine.duration_s' is required (pulse duration in s)");
    } else if (!p.has("file")) {
      throw InputError("study: key 'arbitrary.file' is required (time history CSV)");
    }
  }

  void prepare(AnalysisSystem& system, const std::string&) override;
  Results run(const AnalysisSystem& system, Progress& progress) const override;

 private:
  struct Run {
    std::string solver;
    ResponseHistory h;
    std::vector<ChannelExtreme> ext;
    double ms = 0.0;
  };
  /// The exact modal solution (kept in `exact` for the SRS) and its extremes, refined on a
  /// finer grid if the output step is too coarse for the highest mode.
  Run exactRun(const SixDofSystem& sys, std::unique_ptr<ExactTransient>& exact) const;
  /// The time integrator's history (with progress) and its sampled extremes; `rep` receives
  /// its counters.
  Run integratorRun(const IsolatedMassSystem& iso, Progress& progress, IntegrationReport& rep) const;
  /// InputError naming the key and the numbers if the samples of this run would take more than
  /// kMaxShockBytes (estimated from the grids prepare made; nothing is allocated yet).
  void checkMemory(const IsolatedMassSystem& iso) const;
  /// One line per run: its time and how its extremes were found.
  void costLines(const std::vector<Run>& runs, const IntegrationReport& rep, Results& rec) const;
  /// The largest |integrator - exact| of every kind of channel over the history, relative to
  /// its peak.
  void crossCheckTable(const SixDofSystem& sys, const Units& u, const std::vector<Run>& runs, Results& rec) const;
  /// Every run's time history: base acceleration and the CG channels (CSV only).
  void historyTables(const IsolatedMassSystem& iso, const std::vector<Run>& runs, Results& rec) const;
  void extremeTables(const IsolatedMassSystem& iso, const std::vector<Run>& runs, Results& rec) const;
  void srsTable(const IsolatedMassSystem& iso, const ExactTransient* exact, const std::vector<Run>& runs, Results& rec) const;
  const tables::shock::Specs& specs() const { return pulse_ ? tables::shock::halfSine() : tables::shock::arbitrary(); }

  std::string name_;
  bool pulse_;
  ParamSet p_;
  Axis axis_ = Axis::Y;
  bool exact_ = true, cvode_ = true, srs_ = true;
  std::shared_ptr<BaseInput> input_;
  std::vector<double> times_;
  double input_dt_ = 0.0;  ///< uniform step of the input samples for its SRS
  std::string title_, note_;
};

void Shock::prepare(AnalysisSystem& system, const std::string&) {
  auto& iso = system.as<IsolatedMassSystem>(name_);
  const ParamSet& p = p_;
  const double f1 = iso.system().modes().frequencyHz(0), f6 = iso.system().modes().frequencyHz(5);
  const double g = iso.model().units.gravitySI();
  double default_step = 0.0;
  bool record_grid = false;
  if (pulse_) {
    const double A = p.real("amplitude_g"), T = p.real("duration_s");
    input_ = std::make_shared<BaseInput>(BaseInput::halfSine(A, T));
    title_ = significant(A / g) + " G, " + significant(T) + " s half-sine pulse along " + axisName(axis_);
    default_step = std::min(T / 20.0, 1.0 / (20.0 * f6));
    input_dt_ = T / 200.0;
  } else {
    const std::string unit = p.text("acceleration_unit");
    const double factor =
        (unit == "G" ? g : unit == "m/s^2" ? 1.0 : Units(UnitSystem::US).factor(Quantity::Acceleration)) * p.real("scale");
    const TimeHistory h = readTimeHistory(p.text("file"), factor);
    input_ = std::make_shared<BaseInput>(BaseInput::piecewiseLinear(h.time, h.accel, h.source));
    title_ = "time history " + h.source + " (" + std::to_string(h.time.size()) + " samples, " + significant(h.time.front()) +
             " .. " + significant(h.time.back()) + " s, peak " + significant(input_->peak() / g) + " G) along " + axisName(axis_);
    double dt = 0.0;
    if (input_->uniformSamples(dt)) {
      record_grid = true;
      default_step = dt;
      input_dt_ = dt;
    } else {
      double dmin = h.time[1] - h.time[0];
      for (std::size_t i = 1; i + 1 < h.time.size(); ++i) dmin = std::min(dmin, h.time[i + 1] - h.time[i]);
      default_step = dmin;
      input_dt_ = dmin;
      note_ = "the record is not uniformly sampled: histories and the input SRS use a uniform step of " + significant(dmin) + " s";
    }
  }
  const double t_begin = std::min(0.0, input_->start());
  const double end_time = p.has("end_time_s") ? p.real("end_time_s") : input_->end() + 10.0 / f1;
  const std::string end_origin = p.given("end_time_s") ? p.origin("end_time_s") : "study: key '" + name_ + ".end_time_s'";
  if (!(end_time > t_begin))
    throw InputError(end_origin + ": end_time_s = " + significant(end_time) + " s must come after the start " +
                     significant(t_begin) + " s");
  const double step = p.has("output_step_s") ? p.real("output_step_s") : default_step;
  times_.clear();
  if (record_grid && !p.has("output_step_s") && t_begin == input_->start()) {
    // the record's own samples, continued with the same step
    for (const auto& seg : input_->segments()) times_.push_back(seg.t0);
    times_.push_back(input_->end());
    for (double t = input_->end() + step; t < end_time - 1e-9 * step; t += step) times_.push_back(t);
    if (end_time > times_.back()) times_.push_back(end_time);
    while (times_.size() > 1 && times_.back() > end_time) times_.pop_back();
  } else {
    times_ = uniformTimes(t_begin, end_time, step);
  }
  if (times_.size() > 5000000) {
    const std::string o = p.given("output_step_s") ? p.origin("output_step_s") : "study: key '" + name_ + ".output_step_s'";
    throw InputError(o + ": more than 5e6 output times; increase the step");
  }
  checkMemory(iso);
  if (cvode_) iso.integrator();
}

void Shock::checkMemory(const IsolatedMassSystem& iso) const {
  const SixDofSystem& sys = iso.system();
  const double channels = double(sys.channels().size()), t0 = times_.front(), t1 = times_.back();
  const double outputs = double(times_.size());
  struct Part {
    std::string what;
    double bytes;
  };
  std::vector<Part> parts;
  const double runs = double(int(exact_) + int(cvode_));
  parts.push_back({"histories: " + significant(runs) + " x " + significant(outputs) + " output times x " +
                       significant(channels) + " channels x 8 bytes",
                   runs * outputs * channels * 8.0});
  if (exact_) {  // the extremes on a grid of 20 samples per period of the highest mode (exactRun)
    const double step_max = 1.0 / (20.0 * sys.dampedModes().maxRate() / kTwoPi);
    double coarse = 0.0;
    for (std::size_t i = 0; i + 1 < times_.size(); ++i) coarse = std::max(coarse, times_[i + 1] - times_[i]);
    if (coarse > step_max) {
      const double n = std::ceil((t1 - t0) / step_max) + 1.0;
      parts.push_back({"extremes: " + significant(n) + " samples (20 per period of the highest mode) x " +
                           significant(channels) + " channels x 8 bytes",
                       n * channels * 8.0});
    }
  }
  if (srs_) {  // srsTable: the input sampled, the response on a fine grid (exact) and its 3 axes
    const double f_max = iso.srs().f_max;
    const double in_dt = std::min(input_dt_, 1.0 / (10.0 * f_max));
    const double n_in = std::floor((input_->end() - t0) / in_dt + 1e-9) + 1.0;
    double n_resp = outputs, per = 3.0 * 8.0;
    if (exact_) {
      const double rdt = std::min(1.0 / (10.0 * f_max), times_.size() > 1 ? times_[1] - times_[0] : t1 - t0);
      n_resp = std::ceil((t1 - t0) / rdt) + 1.0;
      per = (channels + 3.0) * 8.0;
    }
    parts.push_back({"SRS: " + significant(n_resp) + " response samples (10 per period of srs.f_max_hz = " +
                         significant(f_max) + " Hz) x " + significant(per / 8.0) + " values x 8 bytes, " +
                         significant(n_in) + " input samples",
                     n_resp * per + n_in * 8.0});
  }
  if (iso.writeHistories())
    parts.push_back({"history tables: " + significant(runs * outputs) + " rows x 14 cells x " +
                         std::to_string(sizeof(Cell)) + " bytes",
                     runs * outputs * 14.0 * double(sizeof(Cell))});
  double total = 0.0;
  const Part* largest = &parts.front();
  for (const Part& part : parts) {
    total += part.bytes;
    if (part.bytes > largest->bytes) largest = &part;
  }
  if (total <= kMaxShockBytes) return;
  const ParamSet& p = p_;
  const std::string key = p.given("end_time_s") ? "end_time_s" : p.given("output_step_s") ? "output_step_s" : "end_time_s";
  const std::string origin = p.given(key) ? p.origin(key) : "study: key '" + name_ + "." + key + "'";
  throw InputError(origin + ": " + name_ + " from " + significant(t0) + " to " + significant(t1) + " s would hold about " +
                   bytesText(total) + " of samples, more than the limit of " + bytesText(kMaxShockBytes) +
                   " (docs/user-guide.md, \"Limits and input errors\"); the largest part is the " + largest->what +
                   ": shorten end_time_s, increase output_step_s, lower srs.f_max_hz or set output.histories = false");
}

Results Shock::run(const AnalysisSystem& system, Progress& progress) const {
  const auto& iso = system.as<IsolatedMassSystem>(name_);
  const SixDofSystem& sys = iso.system();
  Results rec;
  rec.line("Shock (" + name_ + "): " + title_ + ", from " + significant(times_.front()) + " to " + significant(times_.back()) +
           " s, " + std::to_string(times_.size()) + " output times");
  if (!note_.empty()) {
    rec.line("  note: " + note_);
    rec.warnings.push_back(name_ + ": " + note_);
  }
  std::vector<Run> runs;
  std::unique_ptr<ExactTransient> exact;
  if (exact_) runs.push_back(exactRun(sys, exact));
  IntegrationReport rep;
  if (cvode_) runs.push_back(integratorRun(iso, progress, rep));
  extremeTables(iso, runs, rec);
  costLines(runs, rep, rec);
  rec.evaluations[name_ + "_extremes"] += long(rep.rhs_evaluations);
  if (runs.size() == 2) crossCheckTable(sys, iso.outputUnits(), runs, rec);
  rec.line("");
  if (iso.writeHistories()) historyTables(iso, runs, rec);  // histories: CSV only, they can be long
  if (srs_) srsTable(iso, exact.get(), runs, rec);
  return rec;
}

Shock::Run Shock::exactRun(const SixDofSystem& sys, std::unique_ptr<ExactTransient>& exact) const {
  const auto t0 = Clock::now();
  exact = std::make_unique<ExactTransient>(sys, axis_, *input_);
  Run r{"exact", exact->history(times_), {}, 0.0};
  // extremes need >= 20 samples per period of the highest mode; refine on a finer grid if not
  const double step_max = 1.0 / (20.0 * sys.dampedModes().maxRate() / kTwoPi);
  double coarse = 0.0;
  for (std::size_t i = 0; i + 1 < times_.size(); ++i) coarse = std::max(coarse, times_[i + 1] - times_[i]);
  r.ext = coarse <= step_max ? exact->extremes(r.h)
                             : exact->extremes(exact->history(uniformTimes(times_.front(), times_.back(), step_max)));
  r.ms = msSince(t0);
  return r;
}

Shock::Run Shock::integratorRun(const IsolatedMassSystem& iso, Progress& progress, IntegrationReport& rep) const {
  const auto t0 = Clock::now();
  Run r;
  {
    ProgressTask task(progress, name_ + " (" + iso.integratorKey() + ")", times_.size());
    r = Run{iso.integratorKey(), integrateTransient(iso.system(), axis_, *input_, iso.integrator(), times_, &rep, task.callback()),
            {}, 0.0};
  }
  r.ext = sampledExtremes(r.h);
  r.ms = msSince(t0);
  return r;
}

void Shock::costLines(const std::vector<Run>& runs, const IntegrationReport& rep, Results& rec) const {
  for (const auto& r : runs) {
    std::string line = "  " + r.solver + ": " + fixed(r.ms, 2) + " ms";
    if (r.solver == "exact") line += " (closed form per segment; extremes refined on the derivative, not sampled)";
    else
      line += " (" + std::to_string(rep.steps) + " steps, " + std::to_string(rep.rhs_evaluations) + " right-hand sides, " +
              std::to_string(rep.jacobian_evaluations) + " Jacobians, " + std::to_string(rep.error_test_failures) +
              " rejected steps, " + std::to_string(rep.restarts) + " restart(s) at breakpoints; extremes are the largest samples)";
    rec.line(line);
  }
}

void Shock::crossCheckTable(const SixDofSystem& sys, const Units& u, const std::vector<Run>& runs, Results& rec) const {
  Table x = makeTable(specs().cross_check, u, {{"solver", runs[1].solver}});
  const char* names[3] = {"CG acceleration (x, y, z, rx, ry, rz)", "CG relative displacement and rotation", "isolator deflections"};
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
  rec.add(std::move(x));
  rec.line("");
}

void Shock::historyTables(const IsolatedMassSystem& iso, const std::vector<Run>& runs, Results& rec) const {
  const Units& u = iso.outputUnits();
  const double g = iso.model().units.gravitySI();
  for (const auto& r : runs) {
    Table h = r.solver == "exact" ? makeTable(specs().history, u) : makeTable(specs().history_solver, u, {{"solver", r.solver}});
    for (std::size_t i = 0; i < r.h.time.size(); ++i) {
      std::vector<Cell> row{r.h.time[i], (*input_)(r.h.time[i]) / g};
      appendCg(u, r.h.values.row(Eigen::Index(i)).transpose(), row);
      h.rows.push_back(std::move(row));
    }
    rec.add(std::move(h));
  }
}

void Shock::extremeTables(const IsolatedMassSystem& iso, const std::vector<Run>& runs, Results& rec) const {
  const Units& u = iso.outputUnits();
  Table tr = makeTable(specs().extremes, u), rr = makeTable(specs().rotation, u), ir = makeTable(specs().isolators, u);
  const auto& dof = dofNames();
  for (const auto& r : runs) {
    for (int j = 0; j < 6; ++j) {
      const ChannelExtreme& a = r.ext[std::size_t(ChannelSet::kAcceleration + j)];
      const ChannelExtreme& d = r.ext[std::size_t(j)];
      const Quantity qa = cgQuantity(ChannelSet::kAcceleration + j), qd = cgQuantity(j);
      std::vector<Cell> row{r.solver, std::string(dof[std::size_t(j)]), toOut(u, qa, a.max), a.t_max, toOut(u, qa, a.min),
                            a.t_min, toOut(u, qd, d.max), d.t_max, toOut(u, qd, d.min), d.t_min};
      (j < 3 ? tr : rr).rows.push_back(std::move(row));
    }
    const auto& m = iso.model();
    for (std::size_t i = 0; i < m.isolators.size(); ++i)
      for (int a = 0; a < 3; ++a) {
        const ChannelExtreme& e = r.ext[std::size_t(ChannelSet::kIsolators + 3 * int(i) + a)];
        ir.rows.push_back({r.solver, m.isolators[i].name, std::string(1, "xyz"[a]), toOut(u, Quantity::Length, e.max), e.t_max,
                           toOut(u, Quantity::Length, e.min), e.t_min});
      }
  }
  for (Table* t : {&tr, &rr, &ir}) {
    rec.add(std::move(*t));
    rec.line("");
  }
}

void Shock::srsTable(const IsolatedMassSystem& iso, const ExactTransient* exact, const std::vector<Run>& runs,
                     Results& rec) const {
  const SrsSettings& srs = iso.srs();
  const double g = iso.model().units.gravitySI();
  const auto freqs = srsFrequencies(srs.f_min, srs.f_max, srs.points_per_octave);
  const double zeta = 0.5 / srs.q;
  const double t0 = times_.front(), t1 = times_.back();
  const double in_dt = std::min(input_dt_, 1.0 / (10.0 * srs.f_max));
  const std::size_t n_in = std::size_t(std::floor((input_->end() - t0) / in_dt + 1e-9)) + 1;
  const SrsResult srs_in = shockResponseSpectrum(input_->sample(t0, in_dt, n_in), in_dt, freqs, zeta);
  // response: the exact solution on a fine uniform grid, else the integrator's history
  std::vector<std::vector<double>> resp(3);
  double rdt = 0.0;
  if (exact) {
    rdt = std::min(1.0 / (10.0 * srs.f_max), (times_[1] - times_[0]));
    const ResponseHistory hf = exact->history(uniformTimes(t0, t1, rdt));
    for (int a = 0; a < 3; ++a)
      for (Eigen::Index i = 0; i + 1 < hf.values.rows(); ++i) resp[std::size_t(a)].push_back(hf.values(i, ChannelSet::kAcceleration + a));
  } else {
    const ResponseHistory& h = runs.back().h;
    rdt = h.time[1] - h.time[0];
    for (int a = 0; a < 3; ++a)
      for (Eigen::Index i = 0; i + 1 < h.values.rows(); ++i) resp[std::size_t(a)].push_back(h.values(i, ChannelSet::kAcceleration + a));
    if (rdt > 1.0 / (10.0 * srs.f_max))
      rec.warn(name_ + ": the response SRS above " + significant(0.1 / rdt) + " Hz is under-sampled (output step " +
               significant(rdt) + " s); use solver = exact or a smaller output_step_s");
  }
  Table st = makeTable(specs().srs, iso.outputUnits(), {{"q", significant(srs.q)}});
  std::vector<SrsResult> out;
  for (int a = 0; a < 3; ++a) out.push_back(shockResponseSpectrum(resp[std::size_t(a)], rdt, freqs, zeta));
  for (std::size_t i = 0; i < freqs.size(); ++i) {
    std::vector<Cell> row{freqs[i], srs_in.positive[i] / g, srs_in.negative[i] / g, srs_in.maximax[i] / g};
    for (int a = 0; a < 3; ++a) row.emplace_back(out[std::size_t(a)].maximax[i] / g);
    st.rows.push_back(std::move(row));
  }
  auto peakOf = [&](const std::vector<double>& v, double& f) {
    const std::size_t k = std::size_t(std::max_element(v.begin(), v.end()) - v.begin());
    f = freqs[k];
    return v[k];
  };
  double fi = 0.0, fr = 0.0;
  const double pi_ = peakOf(srs_in.maximax, fi), pr = peakOf(out[std::size_t(int(axis_))].maximax, fr);
  rec.line("  SRS (Q = " + significant(srs.q) + ", " + std::to_string(freqs.size()) + " frequencies " +
           significant(freqs.front()) + " .. " + significant(freqs.back()) + " Hz, " + name_ + "_srs.csv): input peak " +
           significant(pi_ / g, 5) + " G at " + significant(fi, 5) + " Hz; CG " + axisName(axis_) + " response peak " +
           significant(pr / g, 5) + " G at " + significant(fr, 5) + " Hz");
  rec.line("");
  rec.add(std::move(st));
}

ParamSchema shockSchema(bool pulse) {
  ParamSchema sc;
  sc.text("axis", "", {}, "input axis x, y or z (required)");
  if (pulse) {
    sc.real("amplitude_g", std::nullopt, Quantity::AccelerationG, "peak base acceleration [G] (required)");
    sc.real("duration_s", std::nullopt, Quantity::Time, "pulse duration [s] (required)", 1e-9);
  } else {
    sc.path("file", "time history: two columns time [s], base acceleration (required)");
    sc.text("acceleration_unit", "G", {"G", "m/s^2", "in/s^2"}, "unit of the file's acceleration column");
    sc.real("scale", 1.0, Quantity::Dimensionless, "multiplier applied to the acceleration column");
  }
  sc.real("end_time_s", std::nullopt, Quantity::Time,
          "end of the analysis [s] (default: input end + 10 periods of mode 1; the run's samples must fit in 1 GB)");
  sc.real("output_step_s", std::nullopt, Quantity::Time,
          "time step of the recorded histories [s] (at most 5e6 output times; the run's samples must fit in 1 GB)", 1e-12);
  sc.text("solver", "both", {"exact", "cvode", "both"}, "exact modal solution, the time integrator, or both (cross-check)");
  sc.boolean("srs", true, "shock response spectra of the input and of the CG response");
  return sc;
}

AnalysisInfo shockInfo(bool pulse) {
  AnalysisInfo a;
  a.key = pulse ? "half_sine" : "arbitrary";
  a.description = pulse ? "response to a half-sine base acceleration pulse: extremes, histories, SRS"
                        : "response to a measured base acceleration history (CSV): extremes, histories, SRS";
  a.system = "isolated_mass";
  a.schema = shockSchema(pulse);
  const auto& s = pulse ? tables::shock::halfSine() : tables::shock::arbitrary();
  a.tables = {s.extremes, s.rotation, s.isolators, s.cross_check, s.history, s.history_solver, s.srs};
  a.reads = {"integrator", "srs", "output"};
  a.figures = pulse ? isolator_figures::halfSineFigures : isolator_figures::arbitraryFigures;
  return a;
}

}  // namespace

AnalysisInfo halfSineInfo() { return shockInfo(true); }
AnalysisInfo arbitraryInfo() { return shockInfo(false); }
std::unique_ptr<Analysis> makeHalfSine(const ParamSet& p) { return std::make_unique<Shock>(p, true); }
std::unique_ptr<Analysis> makeArbitrary(const ParamSet& p) { return std::make_unique<Shock>(p, false); }

}  // namespace isolator::analyses

}  // namespace whirl
