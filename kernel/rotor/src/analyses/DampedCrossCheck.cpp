// The cross-check of the damped analyses: the pairing of two strategies' modes and its table.
#include "DampedCrossCheck.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "Analyses.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/rotor/analyses/DampedTables.hpp"

namespace whirl::rotor_analyses {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- the cross-check: pairing by mode shape and eigenvalue
//
// Each mode of strategy a is paired with at most one mode of strategy b, and each mode of b
// with at most one of a, among the modes of the same speed (damped_modes), window and whirl
// problem: there both strategies' shapes have the rows of one DampedSystem::dofs(). The score
// of a candidate pair adds the shape and the eigenvalue disagreement, each scaled to 1 at its
// warning limit:
//   (1 - MAC) / (1 - 0.9)  +  |s_b - s_a| / (|s_a| (1e-4 + 3 zeta^2)),
// MAC = |u^H v|^2 / (|u|^2 |v|^2) of the shapes u, v, zeta the larger |zeta| of the two. The
// pairs are taken greedily, the lowest score first, each mode once. Two close modes (x and y on
// anisotropic bearings) whose frequency difference is below the difference of the two
// strategies' definitions are told apart by their shapes, where the nearest frequency is not.
// A pair is a disagreement if its nu (the seed's nu_a, the state space's |s|) differ by more
// than 1e-4 + 3 zeta^2 relative (their definitions differ at second order in the damping:
// 0.8 to 1.7 zeta^2 on the rotors of docs/damped.md) or its MAC is below 0.9; so is a mode of
// either strategy left without a partner. One warning each.

constexpr double kMacMin = 0.9;

/// |u^H v|^2 / (|u|^2 |v|^2); NaN if the shapes have different rows or one is zero.
double modalAssurance(const Eigen::VectorXcd& u, const Eigen::VectorXcd& v) {
  const double uu = u.squaredNorm(), vv = v.squaredNorm();
  if (u.size() != v.size() || !(uu > 0.0) || !(vv > 0.0)) return kNaN;
  return std::norm(u.dot(v)) / (uu * vv);
}

/// The relative frequency difference the definitions of nu_a and |s| allow: 1e-4 + 3 zeta^2.
double frequencyTolerance(const DampedMode& a, const DampedMode& b) {
  const double zeta = std::max(std::fabs(a.zeta), std::fabs(b.zeta));
  return 1e-4 + 3.0 * zeta * zeta;
}

/// A mode of strategy a and its partner of strategy b; either null: a mode without a partner.
struct ModePair {
  const DampedModeResult* a = nullptr;
  const DampedModeResult* b = nullptr;
  double mac = kNaN;
};

bool sameGroup(const DampedModeResult& m, const DampedModeResult& n, bool synchronous) {
  return (synchronous || m.mode.spin == n.mode.spin) && m.window == n.window && m.problem == n.problem;
}

/// The pairing score of m (strategy a) and n (strategy b): lower is more alike.
double pairScore(const DampedModeResult& m, const DampedModeResult& n, double mac) {
  const double shape = (1.0 - (std::isfinite(mac) ? mac : 0.0)) / (1.0 - kMacMin);
  const double s = std::abs(n.mode.eigenvalue - m.mode.eigenvalue) /
                   (std::abs(m.mode.eigenvalue) * frequencyTolerance(m.mode, n.mode));
  return std::isfinite(shape + s) ? shape + s : std::numeric_limits<double>::infinity();
}

/// The pairs in the order of a's modes, then b's modes without a partner.
std::vector<ModePair> pairModes(const DampedModeRun& a, const DampedModeRun& b, bool synchronous) {
  struct Candidate {
    std::size_t i, j;
    double score, mac;
  };
  std::vector<Candidate> c;
  for (std::size_t i = 0; i < a.modes.size(); ++i)
    for (std::size_t j = 0; j < b.modes.size(); ++j)
      if (sameGroup(a.modes[i], b.modes[j], synchronous)) {
        const double mac = modalAssurance(a.modes[i].mode.shape, b.modes[j].mode.shape);
        c.push_back({i, j, pairScore(a.modes[i], b.modes[j], mac), mac});
      }
  std::stable_sort(c.begin(), c.end(), [](const Candidate& x, const Candidate& y) { return x.score < y.score; });
  std::vector<ModePair> out(a.modes.size());
  std::vector<bool> taken(b.modes.size(), false);
  for (std::size_t i = 0; i < a.modes.size(); ++i) out[i].a = &a.modes[i];
  for (const Candidate& k : c)
    if (!out[k.i].b && !taken[k.j]) {
      out[k.i].b = &b.modes[k.j];
      out[k.i].mac = k.mac;
      taken[k.j] = true;
    }
  for (std::size_t j = 0; j < b.modes.size(); ++j)
    if (!taken[j]) out.push_back({nullptr, &b.modes[j], kNaN});
  return out;
}

/// One row of the cross-check table (see crossCheckSpec); the side without a mode is blank.
std::vector<Cell> crossCheckRow(const ModePair& p, bool synchronous) {
  const DampedModeResult& any = p.a ? *p.a : *p.b;
  const auto side = [](const DampedModeResult* m, double (*f)(const DampedMode&)) { return m ? f(m->mode) : kNaN; };
  const auto rpm = [](const DampedMode& m) { return radPerSecToRpm(m.spin); };
  const auto abs_hz = [](const DampedMode& m) { return radPerSecToHz(std::abs(m.eigenvalue)); };
  const auto im_hz = [](const DampedMode& m) { return radPerSecToHz(m.eigenvalue.imag()); };
  const auto zeta = [](const DampedMode& m) { return m.zeta; };
  std::vector<Cell> row;
  if (synchronous) row = {side(p.a, rpm), side(p.b, rpm)};
  else row = {rpm(any.mode)};
  const double diff = p.a && p.b ? p.b->mode.nu / p.a->mode.nu - 1.0 : kNaN;
  for (Cell c : {Cell(long(any.window + 1)), Cell(std::string(problemName(any.problem))), Cell(side(p.a, abs_hz)),
                 Cell(side(p.b, abs_hz)), Cell(diff), Cell(side(p.a, im_hz)), Cell(side(p.b, im_hz)),
                 Cell(side(p.a, zeta)), Cell(side(p.b, zeta)), Cell(p.mac)})
    row.push_back(std::move(c));
  return row;
}

/// "8000 rpm, window 2, coupled: seed_newton's mode at 98.8318 Hz (zeta 0.0339447)"
std::string modeText(const DampedModeResult& m, const std::string& key, bool synchronous) {
  std::ostringstream at;
  at.precision(6);
  if (!synchronous) at << radPerSecToRpm(m.mode.spin) << " rpm, ";
  at << "window " << m.window + 1 << ", " << problemName(m.problem) << ": " << key << "'s mode at "
     << radPerSecToHz(m.mode.nu) << " Hz (zeta " << m.mode.zeta << ")";
  return at.str();
}

/// The warning of a pair that disagrees ("" if it agrees); keys: the strategies of a and b.
std::string disagreement(const ModePair& p, const std::string& a_key, const std::string& b_key, bool synchronous) {
  if (!p.a || !p.b)
    return "cross-check: " + modeText(p.a ? *p.a : *p.b, p.a ? a_key : b_key, synchronous) + " has no " +
           (p.a ? b_key : a_key) + " partner in its window (a mode one strategy misses or the other invents)";
  const double diff = p.b->mode.nu / p.a->mode.nu - 1.0;
  const bool far = !(std::fabs(diff) <= frequencyTolerance(p.a->mode, p.b->mode));
  const bool unlike = std::isfinite(p.mac) && p.mac < kMacMin;
  if (!far && !unlike) return "";
  std::ostringstream w;
  w.precision(3);
  w << "cross-check: " << modeText(*p.a, a_key, synchronous) << " and its " << b_key << " partner ("
    << significant(radPerSecToHz(p.b->mode.nu)) << " Hz, zeta " << significant(p.b->mode.zeta) << ")";
  if (far) w << " differ by " << diff << ", more than the 1e-4 + 3 zeta^2 their definitions allow";
  if (unlike) w << (far ? "; their" : ": their") << " mode shapes have a MAC of " << p.mac << ", below " << kMacMin;
  w << ": not the same mode (one strategy misses a mode or reports one the rotor does not have)";
  return w.str();
}

}  // namespace

Table dampedCrossCheck(const DampedModeRun& a, const DampedModeRun& b, const Units& out, bool synchronous,
                       const std::string& a_key, const std::string& b_key, std::vector<std::string>& disagree) {
  Table t = makeTable(synchronous ? tables::damped_cross_check::criticalSpec() : tables::damped_cross_check::spec(), out,
                      {{"a", a_key}, {"b", b_key}});
  for (const ModePair& p : pairModes(a, b, synchronous)) {
    t.rows.push_back(crossCheckRow(p, synchronous));
    const std::string w = disagreement(p, a_key, b_key, synchronous);
    if (!w.empty()) disagree.push_back(w);
  }
  return t;
}

}  // namespace whirl::rotor_analyses
