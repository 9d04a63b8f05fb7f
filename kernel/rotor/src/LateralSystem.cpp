#include "whirl/rotor/LateralSystem.hpp"

#include <cmath>
#include <sstream>

#include "whirl/rotor/Pedestal.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/Units.hpp"

namespace whirl {

namespace {
/// Largest total phase xi*L (and torsional k*L) of one span.
constexpr double kMaxSpanPhase = 2.0;

double phase(const SegmentSection& s, double length, double nu) {
  const double lateral = s.EI > 0.0 ? std::sqrt(std::sqrt(nu * nu * s.mu / s.EI)) * length : 0.0;
  const double torsional = s.GJ > 0.0 ? nu * std::sqrt(s.rhoJ / s.GJ) * length : 0.0;
  return std::max(lateral, torsional);
}
}  // namespace

std::vector<Support> modelSupports(const RotorModel& model,
                                   const std::vector<const BearingImpedance*>& bearings) {
  if (bearings.size() != model.bearings.size())
    throw Error("modelSupports: one bearing implementation per model bearing is required");
  std::vector<Support> out;
  for (std::size_t b = 0; b < bearings.size(); ++b)
    out.push_back(Support{model.bearings[b].station, bearings[b], model.bearings[b].name, model.bearings[b].origin});
  return out;
}

LateralSystem::LateralSystem(const RotorModel& model, const ElementTransfer& element,
                             std::vector<Support> supports, double nu_max)
    : model_(model), element_(element), supports_(std::move(supports)) {
  splitSegments(nu_max);
  addInertias();
  for (std::size_t i = 0; i < supports_.size(); ++i)
    if (dynamic_cast<const PedestalBearing*>(supports_[i].bearing)) pedestal_supports_.push_back(i);
  cutSpans(requiredNodes(), nu_max);
  fixConstrainedDofs();
}

void LateralSystem::splitSegments(double nu_max) {
  const auto z = model_.stationPositions();
  const int stations = model_.stationCount();
  station_point_.resize(std::size_t(stations));
  const std::vector<int> counts = model_.pieceCounts(element_, nu_max, "lateral");
  point_z_.push_back(z[0]);
  station_point_[0] = 0;
  for (int k = 0; k < int(model_.segments.size()); ++k) {
    const SegmentSection s = model_.section(k);
    const int n = counts[std::size_t(k)];
    const double len = s.length / n;
    int type = -1;  // share the piece type with the previous segment if identical
    if (!types_.empty()) {
      const auto& p = types_.back();
      if (p.length == len && p.section.EI == s.EI && p.section.GJ == s.GJ && p.section.mu == s.mu &&
          p.section.rhoI == s.rhoI && p.section.rhoJ == s.rhoJ)
        type = int(types_.size()) - 1;
    }
    if (type < 0) {
      types_.push_back(PieceType{s, len});
      type = int(types_.size()) - 1;
    }
    for (int p = 0; p < n; ++p) {
      piece_type_.push_back(type);
      point_z_.push_back(p + 1 == n ? z[std::size_t(k) + 1] : z[std::size_t(k)] + (p + 1) * len);
    }
    station_point_[std::size_t(k) + 1] = int(point_z_.size()) - 1;
  }
}

void LateralSystem::addInertias() {
  inertia_.assign(point_z_.size(), NodeInertia{});
  for (int k = 0; k < int(model_.segments.size()); ++k) {
    const EndInertia e = element_.endInertia(model_.section(k));
    for (int st : {k, k + 1}) {
      auto& ni = inertia_[std::size_t(station_point_[std::size_t(st)])];
      ni.mass += e.mass;
      ni.transverse += e.transverse;
      ni.polar += e.polar;
      total_polar_ += e.polar;
    }
  }
  for (const auto& b : model_.bodies) {
    auto& ni = inertia_[std::size_t(station_point_[std::size_t(b.station)])];
    ni.mass += b.mass;
    ni.mass_offset += b.mass * b.cg_offset;
    ni.transverse += b.transverse + b.mass * b.cg_offset * b.cg_offset;
    ni.polar += b.polar;
    total_polar_ += b.polar;
  }
}

std::vector<bool> LateralSystem::requiredNodes() const {
  std::vector<bool> must_be_node(point_z_.size(), false);
  must_be_node.front() = must_be_node.back() = true;
  auto mark = [&](int station) { must_be_node[std::size_t(station_point_[std::size_t(station)])] = true; };
  for (const auto& b : model_.bodies) mark(b.station);
  for (const auto& b : supports_) mark(b.station);
  for (const auto& c : model_.constraints) mark(c.station);
  for (const auto& a : model_.actions) mark(a.station);
  return must_be_node;
}

void LateralSystem::cutSpans(const std::vector<bool>& must_be_node, double nu_max) {
  point_node_.assign(point_z_.size(), -1);
  node_point_.push_back(0);
  point_node_[0] = 0;
  double acc = 0.0;
  int first = 0;
  for (int p = 0; p + 1 < int(point_z_.size()); ++p) {
    const auto& t = types_[std::size_t(piece_type_[std::size_t(p)])];
    const double ph = phase(t.section, t.length, nu_max);
    if (p > first && acc + ph > kMaxSpanPhase) {  // close the span at point p
      spans_.push_back(Span{first, p, int(node_point_.size()) - 1});
      point_node_[std::size_t(p)] = int(node_point_.size());
      node_point_.push_back(p);
      first = p;
      acc = 0.0;
    }
    acc += ph;
    if (must_be_node[std::size_t(p) + 1]) {
      spans_.push_back(Span{first, p + 1, int(node_point_.size()) - 1});
      point_node_[std::size_t(p) + 1] = int(node_point_.size());
      node_point_.push_back(p + 1);
      first = p + 1;
      acc = 0.0;
    }
  }
}

void LateralSystem::fixConstrainedDofs() {
  for (const auto& c : model_.constraints) {
    const int node = point_node_[std::size_t(station_point_[std::size_t(c.station)])];
    if (c.deflection) fixed_dofs_.push_back(2 * node);
    if (c.slope) fixed_dofs_.push_back(2 * node + 1);
  }
}

Matrix4d LateralSystem::pointTransfer(int point, const WhirlPoint& at) const {
  Matrix4d P = Matrix4d::Identity();
  applyPointTransfer(point, at, P);
  return P;
}

void LateralSystem::applyPointTransfer(int point, const WhirlPoint& at, Matrix4d& T) const {
  // u_R = P u_L for the point's inertia (no springs): V_R = V_L - p_ww w - p_wt theta,
  // M_R = M_L + p_tw w + p_tt theta, with the dynamic-stiffness block p of the point.
  // T <- P T changes only the force rows (16 products instead of a 4x4 product's 64).
  const auto& ni = inertia_[std::size_t(point)];
  const double nu2 = at.nu * at.nu;
  const double pww = -nu2 * ni.mass, pwt = -nu2 * ni.mass_offset;
  const double ptt = -nu2 * ni.transverse + double(sign(at.sense)) * at.nu * at.spin * ni.polar;
  for (int c = 0; c < 4; ++c) {
    const double w = T(0, c), theta = T(1, c);
    T(2, c) += pwt * w + ptt * theta;
    T(3, c) -= pww * w + pwt * theta;
  }
}

Matrix4d LateralSystem::spanTransfer(const Span& s, const WhirlPoint& at, LateralWorkspace& ws) const {
  Matrix4d T = ws.piece_stiffness[std::size_t(piece_type_[std::size_t(s.first_point)])];
  for (int p = s.first_point + 1; p < s.last_point; ++p) {
    const NodeInertia& ni = inertia_[std::size_t(p)];
    if (ni.mass != 0.0 || ni.transverse != 0.0 || ni.polar != 0.0) applyPointTransfer(p, at, T);
    T = ws.piece_stiffness[std::size_t(piece_type_[std::size_t(p)])] * T;
  }
  return T;
}

void LateralSystem::assemble(const WhirlPoint& at, LateralWorkspace& ws) const {
  assembleRotor(at, ws);
  for (const Support& sup : supports_) {
    const BearingCoefficients c = sup.bearing->coefficients(at.spin, at.nu);
    if (!isIsotropicStiffness(c)) {
      std::ostringstream os;
      os << sup.origin << ": bearing '" << sup.name
         << "' is anisotropic at " << radPerSecToRpm(at.spin) << " rpm, " << radPerSecToHz(at.nu)
         << " Hz (Kxx != Kyy or Kxy != -Kyx); this whirl-decoupled analysis needs isotropic "
            "bearings (natural_frequencies and critical_speeds solve the coupled problem; for a "
            "Campbell diagram on anisotropic bearings run damped_modes over the speeds with "
            "damped_search.method = state_space: its damped_campbell figure)";
      throw InputError(os.str());
    }
    const int node = point_node_[std::size_t(station_point_[std::size_t(sup.station)])];
    ws.K.add(2 * node, 2 * node, 0.5 * (c.K(0, 0) + c.K(1, 1)));
    ws.K.add(2 * node + 1, 2 * node + 1, 0.5 * (c.K_angular(0, 0) + c.K_angular(1, 1)));
  }
  for (int d : fixed_dofs_) ws.K.constrain(d);
}

void LateralSystem::assembleRotor(const WhirlPoint& at, LateralWorkspace& ws) const {
  const int n = dofCount();
  if (ws.K.size() != n) {
    ws.K.resize(n, 3, 3);
    ws.scratch.resize(n, 3, 3);
  } else {
    ws.K.setZero();
  }
  // piece transfer matrices, once per distinct piece type (stored in piece_stiffness)
  ws.piece_stiffness.resize(types_.size());
  for (std::size_t t = 0; t < types_.size(); ++t)
    ws.piece_stiffness[t] = element_.lateralTransfer(types_[t].section, types_[t].length, at);
  for (const auto& s : spans_) {
    const Matrix4d Ke = lateralDynamicStiffness(spanTransfer(s, at, ws));
    const int d0 = 2 * s.left_node;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) ws.K.add(d0 + i, d0 + j, Ke(i, j));
  }
  const double nu2 = at.nu * at.nu;
  const double gyro = double(sign(at.sense)) * at.nu * at.spin;
  for (int node = 0; node < nodeCount(); ++node) {
    const auto& ni = inertia_[std::size_t(node_point_[std::size_t(node)])];
    const int w = 2 * node, th = w + 1;
    ws.K.add(w, w, -nu2 * ni.mass);
    ws.K.add(w, th, -nu2 * ni.mass_offset);
    ws.K.add(th, w, -nu2 * ni.mass_offset);
    ws.K.add(th, th, -nu2 * ni.transverse + gyro * ni.polar);
  }
}

bool LateralSystem::isotropicSupports(double spin, double nu) const {
  for (const Support& sup : supports_)
    if (!isIsotropicStiffness(sup.bearing->coefficients(spin, nu))) return false;
  return true;
}

namespace {
/// Coupled-system index of a whirl-system DOF d (2 per node: w, theta) of one sense.
inline int coupledIndex(int d, int sense_offset) { return 4 * (d / 2) + sense_offset + d % 2; }
}  // namespace

void LateralSystem::assembleCoupled(double spin, double nu, CoupledWorkspace& ws) const {
  assembleRotor({spin, nu, Whirl::Forward}, ws.forward);
  assembleRotor({spin, nu, Whirl::Backward}, ws.backward);
  const int n = dofCount();
  if (ws.H.size() != 2 * n) {
    ws.H.resize(2 * n, 5, 5);
    ws.scratch.resize(2 * n, 5, 5);
  } else {
    ws.H.setZero();
  }
  // the two senses' rotor parts (band 3 in the 2-per-node numbering -> band 5 here)
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - 3); j <= std::min(n - 1, i + 3); ++j) {
      ws.H.add(coupledIndex(i, 0), coupledIndex(j, 0), ws.forward.K.get(i, j));
      ws.H.add(coupledIndex(i, 2), coupledIndex(j, 2), ws.backward.K.get(i, j));
    }
  }
  // the supports: symmetric stiffness part in whirl components
  auto add = [&](int d, const Matrix2d& K) {
    const double a = 0.5 * (K(0, 0) + K(1, 1));
    const Complex b(0.5 * (K(0, 0) - K(1, 1)), 0.5 * (K(0, 1) + K(1, 0)));
    const int f = coupledIndex(d, 0), bw = coupledIndex(d, 2);
    ws.H.add(f, f, a);
    ws.H.add(bw, bw, a);
    ws.H.add(f, bw, b);
    ws.H.add(bw, f, std::conj(b));
  };
  for (const Support& sup : supports_) {
    const BearingCoefficients c = sup.bearing->coefficients(spin, nu);
    const int node = point_node_[std::size_t(station_point_[std::size_t(sup.station)])];
    add(2 * node, c.K);
    add(2 * node + 1, c.K_angular);
  }
  for (int d : fixed_dofs_) {
    ws.H.constrain(coupledIndex(d, 0));
    ws.H.constrain(coupledIndex(d, 2));
  }
}

WideReal LateralSystem::coupledDeterminant(double spin, double nu, CoupledWorkspace& ws) const {
  assembleCoupled(spin, nu, ws);
  ws.H.factorLU();
  WideReal det = ws.H.determinant();
  coupledPedestalTerms(spin, nu, &det, nullptr);
  return det;
}

long LateralSystem::coupledNegativeEigenvalues(double spin, double nu, CoupledWorkspace& ws) const {
  assembleCoupled(spin, nu, ws);
  long neg = ws.H.negativeEigenvalueCount(ws.scratch);
  coupledPedestalTerms(spin, nu, nullptr, &neg);
  return neg;
}

void LateralSystem::coupledPedestalTerms(double spin, double nu, WideReal* det, long* negatives) const {
  for (std::size_t i : pedestal_supports_)
    for (const Matrix2d& S : pedestalClampedBlocks(*supports_[i].bearing, spin, nu))
      foldClampedBlock(S, true, det, negatives);
}

void LateralSystem::coupledPointValues(double spin, double nu, const std::vector<Complex>& x, CoupledWorkspace& ws,
                                       std::vector<Complex>& forward, std::vector<Complex>& backward) const {
  // pointValues() is linear in the nodal vector: propagate real and imaginary parts per sense
  const int n = dofCount();
  std::vector<double> re(static_cast<std::size_t>(n)), im(static_cast<std::size_t>(n));
  auto sense = [&](int offset, Whirl w, LateralWorkspace& lw, std::vector<Complex>& out) {
    for (int d = 0; d < n; ++d) {
      re[std::size_t(d)] = x[std::size_t(coupledIndex(d, offset))].real();
      im[std::size_t(d)] = x[std::size_t(coupledIndex(d, offset))].imag();
    }
    const WhirlPoint at{spin, nu, w};
    const std::vector<double> r = pointValues(at, re, lw), i = pointValues(at, im, lw);
    out.resize(r.size());
    for (std::size_t k = 0; k < r.size(); ++k) out[k] = Complex(r[k], i[k]);
  };
  sense(0, Whirl::Forward, ws.forward, forward);
  sense(2, Whirl::Backward, ws.backward, backward);
}

std::vector<double> LateralSystem::pointValues(const WhirlPoint& at, const std::vector<double>& x,
                                               LateralWorkspace& ws) const {
  ws.piece_stiffness.resize(types_.size());
  for (std::size_t t = 0; t < types_.size(); ++t)
    ws.piece_stiffness[t] = element_.lateralTransfer(types_[t].section, types_[t].length, at);
  std::vector<double> out(2 * point_z_.size(), 0.0);
  for (const auto& s : spans_) {
    const Matrix4d K = lateralDynamicStiffness(spanTransfer(s, at, ws));
    Vector4d d;
    d << x[std::size_t(2 * s.left_node)], x[std::size_t(2 * s.left_node + 1)],
        x[std::size_t(2 * s.left_node + 2)], x[std::size_t(2 * s.left_node + 3)];
    const Vector4d loads = K * d;  // (V_L, -M_L, -V_R, M_R)
    Vector4d u(d(0), d(1), -loads(1), loads(0));
    out[std::size_t(2 * s.first_point)] = u(0);
    out[std::size_t(2 * s.first_point + 1)] = u(1);
    for (int p = s.first_point; p < s.last_point; ++p) {
      if (p > s.first_point) u = pointTransfer(p, at) * u;
      u = ws.piece_stiffness[std::size_t(piece_type_[std::size_t(p)])] * u;
      if (p + 1 < s.last_point) {
        out[std::size_t(2 * (p + 1))] = u(0);
        out[std::size_t(2 * (p + 1) + 1)] = u(1);
      }
    }
    out[std::size_t(2 * s.last_point)] = d(2);  // the node value itself, not the propagated one
    out[std::size_t(2 * s.last_point + 1)] = d(3);
  }
  return out;
}

WideReal LateralSystem::determinant(const WhirlPoint& at, LateralWorkspace& ws) const {
  assemble(at, ws);
  ws.K.factorLU();
  WideReal det = ws.K.determinant();
  pedestalTerms(at, &det, nullptr);
  return det;
}

long LateralSystem::negativeEigenvalues(const WhirlPoint& at, LateralWorkspace& ws) const {
  assemble(at, ws);
  long neg = ws.K.negativeEigenvalueCount(ws.scratch);
  pedestalTerms(at, nullptr, &neg);
  return neg;
}

void LateralSystem::pedestalTerms(const WhirlPoint& at, WideReal* det, long* negatives) const {
  for (std::size_t i : pedestal_supports_) {
    for (const Matrix2d& S : pedestalClampedBlocks(*supports_[i].bearing, at.spin, at.nu))
      foldClampedBlock(S, false, det, negatives);
  }
}

WideReal LateralEvaluator::determinant(const WhirlPoint& at) {
  const bool shared = assembled_ && at.spin == at_.spin && at.nu == at_.nu && at.sense == at_.sense;
  if (!shared) system_.assemble(at, ws_);
  assembled_ = false;
  ws_.K.factorLU();
  WideReal det = ws_.K.determinant();
  system_.pedestalTerms(at, &det, nullptr);
  return det;
}

long LateralEvaluator::negativeEigenvalues(const WhirlPoint& at) {
  system_.assemble(at, ws_);
  assembled_ = true;
  at_ = at;
  long neg = ws_.K.negativeEigenvalueCount(ws_.scratch);
  system_.pedestalTerms(at, nullptr, &neg);
  return neg;
}

bool LateralSystem::bearingsConstant(const WhirlPoint& a, const WhirlPoint& b) const {
  for (const Support& sup : supports_) {
    // an undamped pedestal is a degree of freedom here (pedestalTerms): its bearing decides
    const BearingImpedance& src = countedStiffnessSource(*sup.bearing, a.spin, a.nu, b.spin, b.nu);
    const BearingCoefficients ca = src.coefficients(a.spin, a.nu);
    const BearingCoefficients cb = src.coefficients(b.spin, b.nu);
    if (ca.K != cb.K || ca.K_angular != cb.K_angular) return false;
  }
  return true;
}

}  // namespace whirl
