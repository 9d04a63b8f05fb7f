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

}  // namespace

StaticLoadResult staticLoads(const RotorModel& model, const std::vector<const BearingImpedance*>& bearings) {
  if (bearings.size() != model.bearings.size()) throw Error("staticLoads: one implementation per model bearing");
  const int stations = model.stationCount();
  const int n = 2 * stations;
  const double g = model.units.gravitySI();
  const auto z = model.stationPositions();
  BandMatrix<double> K(n, 3, 3);
  std::vector<double> fx(std::size_t(n), 0.0), fy(std::size_t(n), 0.0);
  StaticLoadResult out;
  double moment = 0.0;
  // segments: exact static beam stiffness and the equivalent nodal loads of the uniform
  // weight q per length (consistent loads are exact for a uniform load on a cubic field)
  for (int k = 0; k < int(model.segments.size()); ++k) {
    const SegmentSection s = model.section(k);
    const double l = s.length, q = s.mu * g;
    const Matrix4d Ke = lateralDynamicStiffness(staticBeam(s.EI, l));
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) K.add(2 * k + i, 2 * k + j, Ke(i, j));
    fx[std::size_t(2 * k)] += q * l / 2;
    fx[std::size_t(2 * k + 1)] += q * l * l / 12;
    fx[std::size_t(2 * k + 2)] += q * l / 2;
    fx[std::size_t(2 * k + 3)] -= q * l * l / 12;
    out.weight += q * l;
    moment += q * l * (z[std::size_t(k)] + l / 2);
  }
  for (const auto& b : model.bodies) {  // weight at the CG: force and plane moment W * Delta
    const double W = b.mass * g;
    fx[std::size_t(2 * b.station)] += W;
    fx[std::size_t(2 * b.station + 1)] += W * b.cg_offset;
    out.weight += W;
    moment += W * (z[std::size_t(b.station)] + b.cg_offset);
  }
  out.cg = out.weight > 0 ? moment / out.weight : 0.0;
  // static springs with misalignment e: the spring force k (e - w) acts on the rotor
  std::vector<double> klin(bearings.size()), kang(bearings.size());
  for (std::size_t b = 0; b < bearings.size(); ++b) {
    const auto& spec = model.bearings[b];
    const BearingStatic& st = model.bearings[b].statics;
    // the bearing is evaluated at rest only for a stiffness its static data do not give
    // (a fluid-film bearing cannot be evaluated at standstill)
    if (!st.k || !st.k_theta) {
      if (bearings[b] == nullptr) throw Error("staticLoads: bearing '" + spec.name + "' has no implementation");
      const BearingCoefficients c = bearings[b]->coefficients(0.0, 0.0);
      klin[b] = st.k ? *st.k : c.K(0, 0);
      kang[b] = st.k_theta ? *st.k_theta : c.K_angular(0, 0);
    } else {
      klin[b] = *st.k;
      kang[b] = *st.k_theta;
    }
    if (!(klin[b] > 0.0))
      throw InputError(spec.origin + ": bearing '" + spec.name +
                       "' has no static stiffness (its stiffness at rest is 0); give static_k");
    const int d = 2 * spec.station;
    K.add(d, d, klin[b]);
    K.add(d + 1, d + 1, kang[b]);
    fx[std::size_t(d)] += klin[b] * st.misalignment_x;
    fy[std::size_t(d)] += klin[b] * st.misalignment_y;
  }
  std::vector<int> fixed;
  for (const auto& c : model.constraints) {
    if (c.deflection) fixed.push_back(2 * c.station);
    if (c.slope) fixed.push_back(2 * c.station + 1);
  }
  for (int d : fixed) {
    K.constrain(d);
    fx[std::size_t(d)] = fy[std::size_t(d)] = 0.0;
  }
  BandMatrix<double> work = K;
  if (!work.factorLU() || work.pivotRatio() < 1e-15)
    throw NumericalError(model.source + ": the static system is singular: the bearings and constraints do "
                         "not hold the rotor (at least two lineal supports are needed)");
  work.solve(fx);
  work.solve(fy);
  for (int st = 0; st < stations; ++st) {
    out.deflection_x.push_back(fx[std::size_t(2 * st)]);
    out.slope_x.push_back(fx[std::size_t(2 * st + 1)]);
    out.deflection_y.push_back(fy[std::size_t(2 * st)]);
    out.slope_y.push_back(fy[std::size_t(2 * st + 1)]);
  }
  for (std::size_t b = 0; b < bearings.size(); ++b) {
    const auto& spec = model.bearings[b];
    const BearingStatic& st = model.bearings[b].statics;
    StaticBearingLoad l;
    l.name = spec.name;
    l.station = spec.station;
    const std::size_t d = std::size_t(2 * spec.station);
    l.deflection_x = fx[d];
    l.deflection_y = fy[d];
    l.load_x = klin[b] * (fx[d] - st.misalignment_x);
    l.load_y = klin[b] * (fy[d] - st.misalignment_y);
    l.moment_x = kang[b] * fx[d + 1];
    l.moment_y = kang[b] * fy[d + 1];
    out.bearings.push_back(l);
  }
  return out;
}

}  // namespace whirl
