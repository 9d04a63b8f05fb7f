#include "whirl/rotor/StaticLoads.hpp"

#include <cmath>

#include "whirl/core/Error.hpp"
#include "whirl/element/ElementTransfer.hpp"
#include "whirl/linalg/BandMatrix.hpp"

namespace whirl {

namespace {

/// Transfer matrix of a static massless beam of length l (spec Sec. 5.8, F_b0).
Matrix4d staticBeam(double EI, double l) {
  Matrix4d F;
  F << 1, l, l * l / (2 * EI), l * l * l / (6 * EI), 0, 1, l / EI, l * l / (2 * EI), 0, 0, 1, l, 0, 0, 0, 1;
  return F;
}

/// The static system: the stiffness matrix and the load vectors in the x and y planes (per
/// station: deflection, slope), and the bearings' static stiffnesses.
struct StaticSystem {
  BandMatrix<double> K;
  std::vector<double> fx, fy;
  std::vector<double> klin, kang;  ///< per bearing: lineal and angular
};

/// Adds the segments (exact static beam stiffness and the equivalent nodal loads of their
/// uniform weight q per length: consistent loads are exact for a uniform load on a cubic
/// field) and the bodies' weights at their CGs (force and plane moment W * Delta); sets the
/// rotor's weight and CG.
void addWeights(const RotorModel& model, StaticSystem& sys, StaticLoadResult& out) {
  const double g = model.units.gravitySI();
  const auto z = model.stationPositions();
  double moment = 0.0;
  for (int k = 0; k < int(model.segments.size()); ++k) {
    const SegmentSection s = model.section(k);
    const double l = s.length, q = s.mu * g;
    const Matrix4d Ke = lateralDynamicStiffness(staticBeam(s.EI, l));
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) sys.K.add(2 * k + i, 2 * k + j, Ke(i, j));
    sys.fx[std::size_t(2 * k)] += q * l / 2;
    sys.fx[std::size_t(2 * k + 1)] += q * l * l / 12;
    sys.fx[std::size_t(2 * k + 2)] += q * l / 2;
    sys.fx[std::size_t(2 * k + 3)] -= q * l * l / 12;
    out.weight += q * l;
    moment += q * l * (z[std::size_t(k)] + l / 2);
  }
  for (const auto& b : model.bodies) {
    const double W = b.mass * g;
    sys.fx[std::size_t(2 * b.station)] += W;
    sys.fx[std::size_t(2 * b.station + 1)] += W * b.cg_offset;
    out.weight += W;
    moment += W * (z[std::size_t(b.station)] + b.cg_offset);
  }
  out.cg = out.weight > 0 ? moment / out.weight : 0.0;
}

/// Adds the bearings' static springs with their misalignments e (the spring force k (e - w)
/// acts on the rotor). A bearing is evaluated at rest only for a lineal stiffness its static
/// data do not give (a fluid-film bearing cannot be evaluated at standstill). The angular static
/// stiffness is static_k_theta, 0 (no angular restraint) when not given: the report's Card 7
/// T5, whose blank or 0 means no angular restraint (AFAPL-TR-78-6 Card 7; its sample's
/// statics carry no bearing moments), whatever angular stiffness the dynamic bearing has.
void addBearings(const RotorModel& model, const std::vector<const BearingImpedance*>& bearings, StaticSystem& sys) {
  sys.klin.assign(bearings.size(), 0.0);
  sys.kang.assign(bearings.size(), 0.0);
  for (std::size_t b = 0; b < bearings.size(); ++b) {
    const auto& spec = model.bearings[b];
    const BearingStatic& st = model.bearings[b].statics;
    if (st.k) sys.klin[b] = *st.k;
    else {
      if (bearings[b] == nullptr) throw Error("staticLoads: bearing '" + spec.name + "' has no implementation");
      sys.klin[b] = bearings[b]->coefficients(0.0, 0.0).K(0, 0);
    }
    sys.kang[b] = st.k_theta ? *st.k_theta : 0.0;
    if (!(sys.klin[b] > 0.0))
      throw InputError(spec.origin + ": bearing '" + spec.name +
                       "' has no static stiffness (its stiffness at rest is 0); give static_k");
    const int d = 2 * spec.station;
    sys.K.add(d, d, sys.klin[b]);
    sys.K.add(d + 1, d + 1, sys.kang[b]);
    sys.fx[std::size_t(d)] += sys.klin[b] * st.misalignment_x;
    sys.fy[std::size_t(d)] += sys.klin[b] * st.misalignment_y;
  }
}

/// Fixes the constrained deflections and slopes, then solves for the deflections in both
/// planes (in place of the loads); NumericalError if the supports do not hold the rotor.
void solveStatic(const RotorModel& model, StaticSystem& sys) {
  std::vector<int> fixed;
  for (const auto& c : model.constraints) {
    if (c.deflection) fixed.push_back(2 * c.station);
    if (c.slope) fixed.push_back(2 * c.station + 1);
  }
  for (int d : fixed) {
    sys.K.constrain(d);
    sys.fx[std::size_t(d)] = sys.fy[std::size_t(d)] = 0.0;
  }
  BandMatrix<double> work = sys.K;
  if (!work.factorLU() || work.pivotRatio() < 1e-15)
    throw NumericalError(model.source + ": the static system is singular: the bearings and constraints do "
                         "not hold the rotor (at least two lineal supports are needed)");
  work.solve(sys.fx);
  work.solve(sys.fy);
}

/// The solved deflections and slopes per station, and every bearing's load and moment.
void collectResults(const RotorModel& model, const StaticSystem& sys, StaticLoadResult& out) {
  const std::vector<double>& fx = sys.fx;
  const std::vector<double>& fy = sys.fy;
  for (int st = 0; st < model.stationCount(); ++st) {
    out.deflection_x.push_back(fx[std::size_t(2 * st)]);
    out.slope_x.push_back(fx[std::size_t(2 * st + 1)]);
    out.deflection_y.push_back(fy[std::size_t(2 * st)]);
    out.slope_y.push_back(fy[std::size_t(2 * st + 1)]);
  }
  for (std::size_t b = 0; b < model.bearings.size(); ++b) {
    const auto& spec = model.bearings[b];
    const BearingStatic& st = model.bearings[b].statics;
    StaticBearingLoad l;
    l.name = spec.name;
    l.station = spec.station;
    const std::size_t d = std::size_t(2 * spec.station);
    l.deflection_x = fx[d];
    l.deflection_y = fy[d];
    l.load_x = sys.klin[b] * (fx[d] - st.misalignment_x);
    l.load_y = sys.klin[b] * (fy[d] - st.misalignment_y);
    l.moment_x = sys.kang[b] * fx[d + 1];
    l.moment_y = sys.kang[b] * fy[d + 1];
    out.bearings.push_back(l);
  }
}

}  // namespace

StaticLoadResult staticLoads(const RotorModel& model, const std::vector<const BearingImpedance*>& bearings) {
  if (bearings.size() != model.bearings.size()) throw Error("staticLoads: one implementation per model bearing");
  const int n = 2 * model.stationCount();
  StaticSystem sys{BandMatrix<double>(n, 3, 3), std::vector<double>(std::size_t(n), 0.0),
                   std::vector<double>(std::size_t(n), 0.0), {}, {}};
  StaticLoadResult out;
  addWeights(model, sys, out);
  addBearings(model, bearings, sys);
  solveStatic(model, sys);
  collectResults(model, sys, out);
  return out;
}

}  // namespace whirl
