#pragma once
// Reference rotors of the damped-analysis tests, with their closed forms.
#include <cmath>
#include <complex>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "TestSupport.hpp"
#include "whirl/rotor/DampedAnalysis.hpp"

namespace whirl::test {

inline std::unique_ptr<BearingImpedance> linearBearing(RawParams p) {
  return registry().make<BearingImpedance>("linear", p, Units(), "test bearing");
}
inline std::unique_ptr<DampedEigenStrategy> damped(const std::string& key, RawParams p = {}) {
  return registry().make<DampedEigenStrategy>(key, p, Units(), "test");
}

/// Jeffcott rotor: massless shaft (EI, length L) on two bearings at its ends, disk of mass m
/// (transverse Jt, polar Ip) at midspan. Action stations: the two bearing stations (force),
/// plus the disk station if `disk_action`.
struct Jeffcott {
  double L = 0.8, d = 0.03, E = 2.1e11, m = 20.0, Jt = 0.05, Ip = 0.1;
  double EI() const { return E * kPi * std::pow(d, 4) / 64.0; }
  double ks() const { return 48.0 * EI() / (L * L * L); }
  RotorModel model(bool disk_action) const {
    RotorModel r = uniformShaft(L, d, 2, E);
    for (auto& s : r.segments) s.mass_outer_diameter = 0.0;
    r.bodies.push_back(RigidBody{"disk", 1, m, Ip, Jt, 0.0});
    r.actions.push_back(ActionStation{0, false, true, false});
    if (disk_action) r.actions.push_back(ActionStation{1, false, true, false});
    r.actions.push_back(ActionStation{2, false, true, false});
    return r;
  }
  /// Undamped bounce frequency sqrt(k_eff / m), k_eff = ks (2k) / (ks + 2k).
  double bounce(double k) const { return std::sqrt(ks() * 2 * k / (ks() + 2 * k) / m); }
  /// Forward bounce-mode characteristic m s^2 + ks 2Kb / (ks + 2Kb) = 0, Kb = k + c s - i q:
  /// the cubic m s^2 (ks + 2Kb) + 2 ks Kb = 0, root near the undamped one (Newton in the test).
  std::complex<double> bounceRoot(double k, double c, double q = 0.0) const {
    using C = std::complex<double>;
    const C I(0, 1);
    auto f = [&](C s) {
      const C Kb = k + c * s - I * q;
      return m * s * s * (ks() + 2.0 * Kb) + 2.0 * ks() * Kb;
    };
    auto df = [&](C s) {
      const C Kb = k + c * s - I * q;
      return 2.0 * m * s * (ks() + 2.0 * Kb) + m * s * s * 2.0 * c + 2.0 * ks() * c;
    };
    C s = I * bounce(k);
    for (int it = 0; it < 100; ++it) s -= f(s) / df(s);
    return s;
  }
  /// The seed's zeta for this rotor with the bearing stations retained: the first-order modal
  /// damping ratio c / (2 m_a nu0), m_a = (m / 2) (ks / (ks - m nu0^2))^2 (docs/damped.md).
  double seedZeta(double k, double c) const {
    const double nu0 = bounce(k), r = ks() / (ks() - m * nu0 * nu0);
    return c / (2.0 * 0.5 * m * r * r * nu0);
  }
  /// Disk response to an unbalance U [kg m] at phase phi, spin W: z = F / (ks 2Kb/(ks+2Kb) - m W^2).
  std::complex<double> diskResponse(double k, double c, double U, double phi, double W) const {
    const std::complex<double> I(0, 1), Kb = k + I * W * c, F = U * W * W * std::polar(1.0, phi);
    return F / (ks() * 2.0 * Kb / (ks() + 2.0 * Kb) - m * W * W);
  }
  std::complex<double> journalResponse(double k, double c, double U, double phi, double W) const {
    const std::complex<double> I(0, 1), Kb = k + I * W * c;
    return diskResponse(k, c, U, phi, W) * ks() / (ks() + 2.0 * Kb);
  }
};

}  // namespace whirl::test
