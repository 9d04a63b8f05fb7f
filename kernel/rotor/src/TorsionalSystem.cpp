#include "whirl/rotor/TorsionalSystem.hpp"

#include <cmath>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/Units.hpp"

namespace whirl {

namespace {
/// Largest total torsional phase k*L of one span (its clamped-clamped pole is at pi).
constexpr double kMaxSpanPhase = 2.0;

double torsionalPhase(const SegmentSection& s, double length, double nu) {
  return s.GJ > 0.0 ? nu * std::sqrt(s.rhoJ / s.GJ) * length : 0.0;
}
}  // namespace

TorsionalSystem::TorsionalSystem(const RotorModel& model, const ElementTransfer& element, double nu_max)
    : model_(model), element_(element) {
  splitSegments(nu_max);
  cutSpans(requiredNodes(), nu_max);
  addNodalTerms();
  checkSpans(nu_max);
}

void TorsionalSystem::splitSegments(double nu_max) {
  const auto z = model_.stationPositions();
  const int stations = model_.stationCount();
  station_point_.resize(std::size_t(stations));
  const std::vector<int> counts = model_.pieceCounts(element_, nu_max, "torsional");
  point_z_.push_back(z[0]);
  station_point_[0] = 0;
  for (int k = 0; k < int(model_.segments.size()); ++k) {
    const SegmentSection s = model_.section(k);
    const int n = counts[std::size_t(k)];
    const double len = s.length / n;
    int type = -1;  // share the piece type with the previous segment if identical
    if (!type_section_.empty()) {
      const SegmentSection& p = type_section_.back();
      if (type_length_.back() == len && p.EI == s.EI && p.GJ == s.GJ && p.mu == s.mu &&
          p.rhoI == s.rhoI && p.rhoJ == s.rhoJ)
        type = int(type_section_.size()) - 1;
    }
    if (type < 0) {
      type_section_.push_back(s);
      type_length_.push_back(len);
      type = int(type_section_.size()) - 1;
    }
    for (int p = 0; p < n; ++p) {
      piece_type_.push_back(type);
      point_z_.push_back(p + 1 == n ? z[std::size_t(k) + 1] : z[std::size_t(k)] + (p + 1) * len);
    }
    station_point_[std::size_t(k) + 1] = int(point_z_.size()) - 1;
  }
}

std::vector<bool> TorsionalSystem::requiredNodes() const {
  std::vector<bool> must_be_node(point_z_.size(), false);
  must_be_node.front() = must_be_node.back() = true;
  auto mark = [&](int station) { must_be_node[std::size_t(station_point_[std::size_t(station)])] = true; };
  for (const auto& b : model_.bodies) mark(b.station);
  for (const auto& t : model_.torsional_springs) mark(t.station);
  for (const auto& c : model_.constraints)
    if (c.twist) mark(c.station);
  for (const auto& a : model_.actions)
    if (a.torque) mark(a.station);
  return must_be_node;
}

void TorsionalSystem::cutSpans(const std::vector<bool>& must_be_node, double nu_max) {
  point_node_.assign(point_z_.size(), -1);
  node_point_.push_back(0);
  point_node_[0] = 0;
  double acc = 0.0;
  int first = 0;
  for (int p = 0; p + 1 < int(point_z_.size()); ++p) {
    const int t = piece_type_[std::size_t(p)];
    const double ph = torsionalPhase(type_section_[std::size_t(t)], type_length_[std::size_t(t)], nu_max);
    if (p > first && acc + ph > kMaxSpanPhase) {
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

void TorsionalSystem::addNodalTerms() {
  node_term_inertia_.assign(node_point_.size(), 0.0);
  node_term_spring_.assign(node_point_.size(), 0.0);
  auto nodeOf = [&](int station) { return std::size_t(point_node_[std::size_t(station_point_[std::size_t(station)])]); };
  for (const auto& b : model_.bodies) {
    node_term_inertia_[nodeOf(b.station)] += b.polar;
    body_polar_ += b.polar;
  }
  for (const auto& t : model_.torsional_springs) {
    node_term_spring_[nodeOf(t.station)] += t.k;
    grounded_ = grounded_ || t.k > 0.0;
  }
  for (const auto& c : model_.constraints) {
    if (!c.twist) continue;
    fixed_dofs_.push_back(int(nodeOf(c.station)));
    grounded_ = true;
  }
}

void TorsionalSystem::checkSpans(double nu_max) const {
  TorsionalWorkspace ws;
  pieceTransfers(nu_max, ws);
  for (const Span& s : spans_) {
    const Matrix2d F = spanTransfer(s, ws);
    if (!(F(0, 1) > 0.0)) {
      std::ostringstream os;
      os << "torsion: the span from z = " << point_z_[std::size_t(s.first_point)] << " m to z = "
         << point_z_[std::size_t(s.last_point)] << " m passes its clamped-clamped frequency below "
         << radPerSecToHz(nu_max) << " Hz (element pieces too long for the window); use shorter "
         << "pieces (e.g. element max_piece_phase <= 2)";
      throw NumericalError(os.str());
    }
  }
}

void TorsionalSystem::pieceTransfers(double nu, TorsionalWorkspace& ws) const {
  ws.piece_transfer.resize(type_section_.size());
  for (std::size_t t = 0; t < type_section_.size(); ++t)
    ws.piece_transfer[t] = element_.torsionalTransfer(type_section_[t], type_length_[t], nu);
}

Matrix2d TorsionalSystem::spanTransfer(const Span& s, const TorsionalWorkspace& ws) const {
  // interior points of a span carry no inertia (bodies are nodes)
  Matrix2d T = ws.piece_transfer[std::size_t(piece_type_[std::size_t(s.first_point)])];
  for (int p = s.first_point + 1; p < s.last_point; ++p)
    T = ws.piece_transfer[std::size_t(piece_type_[std::size_t(p)])] * T;
  return T;
}

void TorsionalSystem::assemble(double nu, TorsionalWorkspace& ws) const {
  const int n = dofCount();
  if (ws.K.size() != n) {
    ws.K.resize(n, 1, 1);
    ws.scratch.resize(n, 1, 1);
  } else {
    ws.K.setZero();
  }
  pieceTransfers(nu, ws);
  ws.span_transfer.resize(spans_.size());
  for (std::size_t i = 0; i < spans_.size(); ++i) {
    const Span& s = spans_[i];
    ws.span_transfer[i] = spanTransfer(s, ws);
    const Matrix2d Ke = torsionalDynamicStiffness(ws.span_transfer[i]);
    const int d0 = s.left_node;
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) ws.K.add(d0 + r, d0 + c, Ke(r, c));
  }
  const double nu2 = nu * nu;
  for (int node = 0; node < n; ++node)
    ws.K.add(node, node, node_term_spring_[std::size_t(node)] - nu2 * node_term_inertia_[std::size_t(node)]);
  for (int d : fixed_dofs_) ws.K.constrain(d);
}

WideReal TorsionalSystem::determinant(double nu, TorsionalWorkspace& ws) const {
  assemble(nu, ws);
  ws.K.factorLU();
  return ws.K.determinant();
}

long TorsionalSystem::negativeEigenvalues(double nu, TorsionalWorkspace& ws) const {
  assemble(nu, ws);
  return ws.K.negativeEigenvalueCount(ws.scratch);
}

double TorsionalSystem::endTorque(double nu, TorsionalWorkspace& ws) const {
  WideReal h = determinant(nu, ws);
  for (const Matrix2d& F : ws.span_transfer) h *= F(0, 1);
  return h.toDouble();
}

std::vector<double> TorsionalSystem::pointValues(double nu, const std::vector<double>& x,
                                                 TorsionalWorkspace& ws) const {
  pieceTransfers(nu, ws);
  std::vector<double> out(point_z_.size(), 0.0);
  for (const Span& s : spans_) {
    const Matrix2d F = spanTransfer(s, ws);
    const double phi_l = x[std::size_t(s.left_node)], phi_r = x[std::size_t(s.left_node + 1)];
    // torque just right of the left node from phi_R = F00 phi_L + F01 T_L
    Vector2d t(phi_l, (phi_r - F(0, 0) * phi_l) / F(0, 1));
    out[std::size_t(s.first_point)] = phi_l;
    for (int p = s.first_point; p + 1 < s.last_point; ++p) {
      t = ws.piece_transfer[std::size_t(piece_type_[std::size_t(p)])] * t;
      out[std::size_t(p + 1)] = t(0);
    }
    out[std::size_t(s.last_point)] = phi_r;  // the node value itself
  }
  return out;
}

}  // namespace whirl
