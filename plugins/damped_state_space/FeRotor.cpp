#include "FeRotor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <Eigen/Core>

#include "whirl/core/Error.hpp"

namespace whirl::plugins::state_space {

namespace {
const Complex kI(0.0, 1.0);
using Triplets = std::vector<Eigen::Triplet<Complex>>;

Eigen::Matrix4d elementStiffness(double EI, double l) {
  Eigen::Matrix4d k;
  k << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l, 6 * l, 2 * l * l, -6 * l,
      4 * l * l;
  return k * (EI / (l * l * l));
}

Eigen::Matrix4d elementMass(double mu, double l) {
  Eigen::Matrix4d m;
  m << 156, 22 * l, 54, -13 * l, 22 * l, 4 * l * l, 13 * l, -3 * l * l, 54, 13 * l, 156, -22 * l, -13 * l, -3 * l * l,
      -22 * l, 4 * l * l;
  return m * (mu * l / 420.0);
}

/// A 2x2 support block k between DOF a (journal) and DOF b (pedestal, or ground), in the
/// Cartesian form: coordinates (x, y) of a at ax, ay and of b at bx, by (-1: not a DOF).
void addCartesianBlock(Triplets& t, const Matrix2d& k, int ax, int ay, int bx, int by) {
  const int a[2] = {ax, ay}, b[2] = {bx, by};
  auto put = [&t](int i, int j, double v) {
    if (i >= 0 && j >= 0) t.emplace_back(i, j, v);
  };
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const double v = k(i, j);
      if (v == 0.0) continue;
      put(a[i], a[j], v);
      put(a[i], b[j], -v);
      put(b[i], a[j], -v);
      put(b[i], b[j], v);
    }
}

/// The same block in the whirl form (isotropic: one complex coefficient k - i k_skew).
void addWhirlBlock(Triplets& t, const Matrix2d& k, int a, int b) {
  const Complex v = 0.5 * (k(0, 0) + k(1, 1)) - kI * 0.5 * (k(0, 1) - k(1, 0));
  if (v == Complex(0.0)) return;
  auto put = [&t](int i, int j, Complex x) {
    if (i >= 0 && j >= 0) t.emplace_back(i, j, x);
  };
  put(a, a, v);
  put(a, b, -v);
  put(b, a, -v);
  put(b, b, v);
}

}  // namespace

std::vector<BearingCoefficients> supportCoefficients(const DampedSystem& sys, double spin, double nu) {
  std::vector<BearingCoefficients> out;
  for (const auto& s : sys.supports())
    out.push_back((s.on_pedestal ? s.on_pedestal : s.bearing)->coefficients(spin, nu));
  return out;
}

FeRotor::FeRotor(const DampedSystem& sys, int ne) {
  if (ne < 1) throw InputError("state_space: elements_per_segment must be >= 1");
  number(sys, ne);
  assembleShaft(sys, ne);
}

void FeRotor::number(const DampedSystem& sys, int ne) {
  const AssembledRotor& r = sys.rotor();
  const int nodes = int(r.segments.size()) * ne + 1;
  std::vector<int> fixed_w(std::size_t(nodes), 0), fixed_t(std::size_t(nodes), 0);
  for (const auto& c : r.constraints) {
    if (c.deflection) fixed_w[std::size_t(c.station * ne)] = 1;
    if (c.slope) fixed_t[std::size_t(c.station * ne)] = 1;
  }
  node_dofs_.assign(std::size_t(nodes), StationDofs{});
  supports_.assign(sys.supports().size(), SupportDofs{});
  int plane = 0, cart = 0;
  for (int k = 0; k < nodes; ++k) {
    std::vector<int> group;
    StationDofs& d = node_dofs_[std::size_t(k)];
    if (!fixed_w[std::size_t(k)]) group.push_back(d.w = plane++);
    if (!fixed_t[std::size_t(k)]) group.push_back(d.theta = plane++);
    if (k % ne == 0) {
      for (std::size_t b = 0; b < sys.supports().size(); ++b) {
        const DampedSupport& s = sys.supports()[b];
        if (s.station * ne != k) continue;
        supports_[b].journal = d;
        if (!s.on_pedestal) continue;
        group.push_back(supports_[b].pedestal.w = plane++);
        if (s.pedestal.k_theta > 0.0) group.push_back(supports_[b].pedestal.theta = plane++);
      }
    }
    for (std::size_t g = 0; g < group.size(); ++g) {
      plane_x_.push_back(cart + int(g));
      offset_y_.push_back(int(group.size()));
    }
    cart += 2 * int(group.size());
  }
  cartesian_size_ = cart;
  elements_per_segment_ = ne;
  pedestal_mass_.assign(std::size_t(plane), 0.0);
  pedestal_k_ = pedestal_b_ = pedestal_mass_;
  for (std::size_t b = 0; b < supports_.size(); ++b) {
    const PedestalProperties& p = sys.supports()[b].pedestal;
    if (const int w = supports_[b].pedestal.w; w >= 0) {
      pedestal_mass_[std::size_t(w)] = p.mass;
      pedestal_k_[std::size_t(w)] = p.k;
      pedestal_b_[std::size_t(w)] = p.b;
    }
    if (const int t = supports_[b].pedestal.theta; t >= 0) {
      pedestal_mass_[std::size_t(t)] = p.inertia;
      pedestal_k_[std::size_t(t)] = p.k_theta;
      pedestal_b_[std::size_t(t)] = p.b_theta;
    }
  }
}

void FeRotor::assembleShaft(const DampedSystem& sys, int ne) {
  const AssembledRotor& r = sys.rotor();
  auto addNode = [&](std::vector<Entry>& to, int node, double w, double wt, double t) {
    const StationDofs& d = node_dofs_[std::size_t(node)];
    if (d.w >= 0 && w != 0.0) to.push_back({d.w, d.w, w});
    if (d.w >= 0 && d.theta >= 0 && wt != 0.0) {
      to.push_back({d.w, d.theta, wt});
      to.push_back({d.theta, d.w, wt});
    }
    if (d.theta >= 0 && t != 0.0) to.push_back({d.theta, d.theta, t});
  };
  for (std::size_t k = 0; k < r.segments.size(); ++k) {
    const SegmentSection& s = r.segments[k];
    const double l = s.length / ne;
    const Eigen::Matrix4d ke = elementStiffness(s.EI, l), me = elementMass(s.mu, l);
    for (int e = 0; e < ne; ++e) {
      const StationDofs& a = node_dofs_[std::size_t(int(k) * ne + e)];
      const StationDofs& b = node_dofs_[std::size_t(int(k) * ne + e + 1)];
      const int dof[4] = {a.w, a.theta, b.w, b.theta};
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          if (dof[i] < 0 || dof[j] < 0) continue;
          stiffness_.push_back({dof[i], dof[j], ke(i, j)});
          mass_.push_back({dof[i], dof[j], me(i, j)});
        }
    }
    const EndInertia ei = sys.element().endInertia(s);
    for (int node : {int(k) * ne, int(k + 1) * ne}) {
      addNode(mass_, node, ei.mass, 0.0, ei.transverse);
      addNode(polar_, node, 0.0, 0.0, ei.polar);
    }
  }
  for (const auto& b : r.bodies) {
    const int node = b.station * ne;
    addNode(mass_, node, b.mass, b.mass * b.cg_offset, b.transverse + b.mass * b.cg_offset * b.cg_offset);
    addNode(polar_, node, 0.0, 0.0, b.polar);
  }
}

Quadratic FeRotor::finish(Triplets& k, Triplets& c, Triplets& m, int n) const {
  Quadratic q;
  q.K.resize(n, n);
  q.C.resize(n, n);
  q.M.resize(n, n);
  q.K.setFromTriplets(k.begin(), k.end());
  q.C.setFromTriplets(c.begin(), c.end());
  q.M.setFromTriplets(m.begin(), m.end());
  q.scale = Eigen::VectorXd::Ones(n);
  for (int i = 0; i < n; ++i) {
    const double kii = std::abs(q.K.coeff(i, i)), mii = std::abs(q.M.coeff(i, i));
    if (kii > 0.0) q.scale(i) = 1.0 / std::sqrt(kii);
    else if (mii > 0.0) q.scale(i) = 1.0 / std::sqrt(mii);
  }
  for (SparseC* a : {&q.K, &q.C, &q.M}) *a = q.scale.asDiagonal() * (*a) * q.scale.asDiagonal();
  for (const SparseC* a : {&q.K, &q.C, &q.M})
    for (int col = 0; col < a->outerSize(); ++col)
      for (SparseC::InnerIterator it(*a, col); it; ++it) q.band = std::max(q.band, std::abs(int(it.row()) - col));
  q.norm_K = q.K.norm();
  q.norm_C = q.C.norm();
  q.norm_M = q.M.norm();
  return q;
}

Quadratic FeRotor::cartesian(const DampedSystem& sys, double spin, double nu) const {
  Triplets k, c, m;
  for (const Entry& e : stiffness_) {
    k.emplace_back(xIndex(e.i), xIndex(e.j), e.v);
    k.emplace_back(yIndex(e.i), yIndex(e.j), e.v);
  }
  for (const Entry& e : mass_) {
    m.emplace_back(xIndex(e.i), xIndex(e.j), e.v);
    m.emplace_back(yIndex(e.i), yIndex(e.j), e.v);
  }
  for (const Entry& e : polar_) {  // gyroscopic: +spin Ip from the y slope into the x equation
    c.emplace_back(xIndex(e.i), yIndex(e.j), spin * e.v);
    c.emplace_back(yIndex(e.i), xIndex(e.j), -spin * e.v);
  }
  for (int p = 0; p < planeSize(); ++p)
    for (int xy : {xIndex(p), yIndex(p)}) {
      if (pedestal_k_[std::size_t(p)] != 0.0) k.emplace_back(xy, xy, pedestal_k_[std::size_t(p)]);
      if (pedestal_b_[std::size_t(p)] != 0.0) c.emplace_back(xy, xy, pedestal_b_[std::size_t(p)]);
      if (pedestal_mass_[std::size_t(p)] != 0.0) m.emplace_back(xy, xy, pedestal_mass_[std::size_t(p)]);
    }
  const auto coef = supportCoefficients(sys, spin, nu);
  auto block = [&](const Matrix2d& kb, const Matrix2d& bb, int a, int b) {
    const int ax = a >= 0 ? xIndex(a) : -1, ay = a >= 0 ? yIndex(a) : -1;
    const int bx = b >= 0 ? xIndex(b) : -1, by = b >= 0 ? yIndex(b) : -1;
    addCartesianBlock(k, kb, ax, ay, bx, by);
    addCartesianBlock(c, bb, ax, ay, bx, by);
  };
  for (std::size_t s = 0; s < coef.size(); ++s) {
    const SupportDofs& d = supports_[s];
    block(coef[s].K, coef[s].B, d.journal.w, d.pedestal.w);
    block(coef[s].K_angular, coef[s].B_angular, d.journal.theta, d.pedestal.theta);
  }
  return finish(k, c, m, cartesian_size_);
}

Quadratic FeRotor::whirl(const DampedSystem& sys, double spin, double nu) const {
  Triplets k, c, m;
  for (const Entry& e : stiffness_) k.emplace_back(e.i, e.j, e.v);
  for (const Entry& e : mass_) m.emplace_back(e.i, e.j, e.v);
  for (const Entry& e : polar_) c.emplace_back(e.i, e.j, -kI * spin * e.v);
  for (int p = 0; p < planeSize(); ++p) {
    if (pedestal_k_[std::size_t(p)] != 0.0) k.emplace_back(p, p, pedestal_k_[std::size_t(p)]);
    if (pedestal_b_[std::size_t(p)] != 0.0) c.emplace_back(p, p, pedestal_b_[std::size_t(p)]);
    if (pedestal_mass_[std::size_t(p)] != 0.0) m.emplace_back(p, p, pedestal_mass_[std::size_t(p)]);
  }
  const auto coef = supportCoefficients(sys, spin, nu);
  for (std::size_t s = 0; s < coef.size(); ++s) {
    const SupportDofs& d = supports_[s];
    addWhirlBlock(k, coef[s].K, d.journal.w, d.pedestal.w);
    addWhirlBlock(c, coef[s].B, d.journal.w, d.pedestal.w);
    addWhirlBlock(k, coef[s].K_angular, d.journal.theta, d.pedestal.theta);
    addWhirlBlock(c, coef[s].B_angular, d.journal.theta, d.pedestal.theta);
  }
  return finish(k, c, m, planeSize());
}

}  // namespace whirl::plugins::state_space
