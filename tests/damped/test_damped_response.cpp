// Forced response: unbalance (synchronous) and asynchronous excitation of the Jeffcott rotor
// against closed forms, response along the rotor, bearing forces, peaks, orbit parameters.
#include <gtest/gtest.h>

#include "CliSupport.hpp"
#include "DampedTestSupport.hpp"
#include "whirl/core/Error.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace whirl;
using whirl::test::kPi;

namespace {

/// Jeffcott with four segments (stations at 0, L/4, L/2, 3L/4, L), disk at station 3 (index 2);
/// action stations at the bearings and the disk.
RotorModel jeffcott4(const test::Jeffcott& J) {
  RotorModel r = test::uniformShaft(J.L, J.d, 4, J.E);
  for (auto& s : r.segments) s.mass_outer_diameter = 0.0;
  r.bodies.push_back(RigidBody{"disk", 2, J.m, J.Ip, J.Jt, 0.0});
  for (int st : {0, 2, 4}) r.actions.push_back(ActionStation{st, false, true, false});
  return r;
}

}  // namespace

// Amplitude and phase of the disk and journal orbits, and the bearing force, versus speed:
// z_d = m e W^2 e^{i phi} / (ks 2Kb/(ks + 2Kb) - m W^2), Kb = k + i W b, z_b = z_d ks/(ks + 2Kb).
TEST(DampedUnbalance, JeffcottAmplitudePhaseAndBearingForceClosedForm) {
  const test::Jeffcott J;
  const RotorModel r = jeffcott4(J);
  const double k = 2.0e6, c = 1500.0, U = 2e-4, phi = 0.7;  // 2e-4 kg m = 200 g mm at 40 deg
  const auto b = test::linearBearing(test::params({{"k", "2e6"}, {"b", "1500"}}));
  auto el = test::element("euler_distributed");
  const LevelOne l1(r, *el, 2 * kPi * 300);
  const LevelTwo l2(l1, {{"left", 0, b.get()}, {"right", 4, b.get()}});
  const std::vector<Unbalance> ub = {{2, U, phi}};
  for (double rpm : {500.0, 1500.0, 2400.0, 3000.0, 6000.0}) {
    const double W = rpm * 2 * kPi / 60;
    const ResponsePoint p = forcedResponse(l2, W, W, unbalanceLoads(ub, W));
    const std::complex<double> zd = J.diskResponse(k, c, U, phi, W), zb = J.journalResponse(k, c, U, phi, W);
    ASSERT_EQ(p.orbits.size(), 3u);
    EXPECT_NEAR(p.orbits[1].major / std::abs(zd), 1.0, 1e-9) << rpm;
    EXPECT_NEAR(p.orbits[1].minor / std::abs(zd), 1.0, 1e-9) << rpm;  // a forward circle
    EXPECT_NEAR(std::remainder(p.orbits[1].phase - std::arg(zd), 2 * kPi), 0.0, 1e-9) << rpm;
    EXPECT_NEAR(std::abs(p.backward[1]), 0.0, 1e-12 * std::abs(zd));
    EXPECT_NEAR(p.orbits[0].major / std::abs(zb), 1.0, 1e-9) << rpm;
    EXPECT_NEAR(std::remainder(p.orbits[0].phase - std::arg(zb), 2 * kPi), 0.0, 1e-9) << rpm;
    // bearing force Kb z_b, a rotating force of the same magnitude in x and y
    const std::complex<double> Kb = k + std::complex<double>(0, W * c);
    ASSERT_EQ(p.bearing_forces.size(), 2u);
    EXPECT_NEAR(std::abs(p.bearing_forces[0].fx) / std::abs(Kb * zb), 1.0, 1e-9) << rpm;
    EXPECT_NEAR(std::abs(p.bearing_forces[0].fy) / std::abs(Kb * zb), 1.0, 1e-9) << rpm;
    EXPECT_NEAR(p.bearing_forces[1].orbit.major / std::abs(Kb * zb), 1.0, 1e-9) << rpm;
    // recovered along the rotor: at L/4 of a massless simply supported beam under a central
    // load, w = z_b + (11/16)(z_d - z_b)
    const auto along = responseAlongRotor(l2, p);
    ASSERT_EQ(along.size(), 5u);
    const std::complex<double> quarter = zb + 11.0 / 16.0 * (zd - zb);
    EXPECT_NEAR(std::abs(along[1].w_forward - quarter) / std::abs(zd), 0.0, 1e-9) << rpm;
    EXPECT_NEAR(std::abs(along[3].w_forward - quarter) / std::abs(zd), 0.0, 1e-9) << rpm;
    EXPECT_NEAR(std::abs(along[2].w_forward - zd) / std::abs(zd), 0.0, 1e-10) << rpm;
    EXPECT_NEAR(along[2].deflection.major / std::abs(zd), 1.0, 1e-10);
  }
}

// The resonance peak of the disk amplitude is located exactly (not at a grid point): the
// reference maximises the closed form by golden-section search in the test.
TEST(DampedUnbalance, PeakLocatedExactlyBetweenGridPoints) {
  const test::Jeffcott J;
  const RotorModel r = jeffcott4(J);
  const double k = 2.0e6, c = 1500.0, U = 2e-4;
  const auto b = test::linearBearing(test::params({{"k", "2e6"}, {"b", "1500"}}));
  auto el = test::element("euler_distributed");
  const LevelOne l1(r, *el, 2 * kPi * 300);
  const LevelTwo l2(l1, {{"left", 0, b.get()}, {"right", 4, b.get()}});
  const std::vector<Unbalance> ub = {{2, U, 0.0}};
  std::vector<double> speeds;
  std::vector<ResponsePoint> sweep;
  for (int i = 0; i < 25; ++i) {
    const double W = 2 * kPi * (5.0 + 2.0 * i);  // 5 .. 53 Hz
    speeds.push_back(W);
    sweep.push_back(forcedResponse(l2, W, W, unbalanceLoads(ub, W)));
  }
  const auto peaks = responsePeaks(speeds, sweep,
                                   [&](double W) { return forcedResponse(l2, W, W, unbalanceLoads(ub, W)); });
  // reference: golden-section maximum of |z_d(W)|
  double a = 2 * kPi * 20, bb = 2 * kPi * 50;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 200; ++it) {
    const double x1 = bb - g * (bb - a), x2 = a + g * (bb - a);
    if (std::abs(J.diskResponse(k, c, U, 0, x1)) > std::abs(J.diskResponse(k, c, U, 0, x2))) bb = x2;
    else a = x1;
  }
  const double ref = 0.5 * (a + bb);
  const ResponsePeak* disk = nullptr;
  for (const auto& p : peaks)
    if (p.dof == 1) disk = &p;
  ASSERT_NE(disk, nullptr);
  EXPECT_NEAR(disk->at / ref, 1.0, 1e-7);
  EXPECT_NEAR(disk->amplitude / std::abs(J.diskResponse(k, c, U, 0, ref)), 1.0, 1e-12);
  EXPECT_GT(std::fabs(disk->at - speeds[std::size_t(disk->grid_index)]), 1e-3);  // not a grid point
}

// Asynchronous response at fixed speed: a space-fixed vertical force P at the disk gives
// F_+ = F_- = P/2; the bounce mode has no gyroscopic term, so x = P / D(nu), y = 0 (a
// straight line along x), D = ks 2Kb/(ks + 2Kb) - m nu^2. Rotating forward / backward forces
// give forward / backward circles. With cross-coupled bearings the senses differ: an ellipse.
TEST(DampedAsynchronous, SpaceFixedAndRotatingExcitationClosedForm) {
  const test::Jeffcott J;
  const RotorModel r = jeffcott4(J);
  const double k = 2.0e6, c = 1500.0, q = 4e5, P = 100.0;
  auto el = test::element("euler_distributed");
  const LevelOne l1(r, *el, 2 * kPi * 300);
  const std::complex<double> I(0, 1);
  auto D = [&](double nu, double cross) {
    const std::complex<double> Kb = k + I * nu * c - I * cross;
    return J.ks() * 2.0 * Kb / (J.ks() + 2.0 * Kb) - J.m * nu * nu;
  };
  const double spin = 2 * kPi * 60;
  {
    const auto b = test::linearBearing(test::params({{"k", "2e6"}, {"b", "1500"}}));
    const LevelTwo l2(l1, {{"left", 0, b.get()}, {"right", 4, b.get()}});
    for (double f : {10.0, 33.0, 80.0}) {
      const double nu = 2 * kPi * f;
      const ResponsePoint sf = forcedResponse(l2, spin, nu, {spaceFixedLoad(2, false, P, 0.0)});
      const std::complex<double> x = sf.forward[1] + sf.backward[1], y = -I * sf.forward[1] + I * sf.backward[1];
      EXPECT_NEAR(std::abs(x - P / D(nu, 0.0)) / std::abs(P / D(nu, 0.0)), 0.0, 1e-9) << f;
      EXPECT_NEAR(std::abs(y) / std::abs(x), 0.0, 1e-9) << f;
      EXPECT_NEAR(sf.orbits[1].ellipticity, 1.0, 1e-9);
      EXPECT_NEAR(sf.orbits[1].minor / sf.orbits[1].major, 0.0, 1e-9);
      EXPECT_NEAR(sf.orbits[1].inclination, 0.0, 1e-9);
      // horizontal force: a line along y
      const ResponsePoint hz = forcedResponse(l2, spin, nu, {spaceFixedLoad(2, false, 0.0, P)});
      EXPECT_NEAR(std::fabs(hz.orbits[1].inclination), kPi / 2, 1e-9);
      // rotating forward and backward loads
      const ResponsePoint fw = forcedResponse(l2, spin, nu, {{2, false, P, 0.0}});
      EXPECT_NEAR(fw.orbits[1].minor / std::abs(P / D(nu, 0.0)), 1.0, 1e-9);
      const ResponsePoint bw = forcedResponse(l2, spin, nu, {{2, false, 0.0, P}});
      EXPECT_NEAR(bw.orbits[1].minor / std::abs(P / D(nu, 0.0)), -1.0, 1e-9);
    }
  }
  {
    const auto b = test::linearBearing(
        test::params({{"k", "2e6"}, {"b", "1500"}, {"kxy", std::to_string(q)}, {"kyx", std::to_string(-q)}}));
    const LevelTwo l2(l1, {{"left", 0, b.get()}, {"right", 4, b.get()}});
    const double nu = 2 * kPi * 30;
    const ResponsePoint sf = forcedResponse(l2, spin, nu, {spaceFixedLoad(2, false, P, 0.0)});
    const std::complex<double> a = 0.5 * P / D(nu, q), bb = 0.5 * P / D(nu, -q);
    EXPECT_NEAR(std::abs(sf.forward[1] - a) / std::abs(a), 0.0, 1e-9);
    EXPECT_NEAR(std::abs(sf.backward[1] - bb) / std::abs(bb), 0.0, 1e-9);
    EXPECT_NEAR(sf.orbits[1].major / (std::abs(a) + std::abs(bb)), 1.0, 1e-9);
    EXPECT_GT(sf.orbits[1].ellipticity, 0.0);
    EXPECT_LT(sf.orbits[1].ellipticity, 1.0);
  }
}

// Orbit parameters by hand for a general ellipse (semi-axes A > B, major axis at alpha from
// +x), traversed forward and backward: x(t) = A cos(alpha) cos(t) -/+ B sin(alpha) sin(t),
// y(t) = A sin(alpha) cos(t) +/- B cos(alpha) sin(t). (Circles and the straight line:
// Orbit.ForwardBackwardLineAndEllipseByHand in tests/plugins/test_level2.cpp.)
TEST(Orbit, RotatedEllipseForwardAndBackwardByHand) {
  const std::complex<double> I(0, 1);
  const double A = 3.0, B = 1.2, alpha = 0.5;
  for (int sense : {1, -1}) {
    const std::complex<double> X = A * std::cos(alpha) + double(sense) * I * B * std::sin(alpha);
    const std::complex<double> Y = A * std::sin(alpha) - double(sense) * I * B * std::cos(alpha);
    std::complex<double> a, b;
    whirlFromCartesian(X, Y, a, b);
    const Orbit o = orbitFromWhirl(a, b);
    EXPECT_NEAR(o.major, A, 1e-14);
    EXPECT_NEAR(o.minor, sense * B, 1e-14);
    EXPECT_NEAR(o.inclination, alpha, 1e-14);
    EXPECT_NEAR(o.ellipticity, (A - B) / (A + B), 1e-14);
    EXPECT_NEAR(o.phase, alpha, 1e-14);  // at t = 0 the centre is at A e^{i alpha}
    // sample the orbit: the largest radius is A at angle alpha, the smallest B
    double rmax = 0, rmin = 1e9;
    for (int i = 0; i < 3600; ++i) {
      const double t = 2 * kPi * i / 3600.0;
      const double x = std::real(X * std::exp(I * t)), y = std::real(Y * std::exp(I * t));
      rmax = std::max(rmax, std::hypot(x, y));
      rmin = std::min(rmin, std::hypot(x, y));
    }
    EXPECT_NEAR(rmax, A, 1e-5);
    EXPECT_NEAR(rmin, B, 1e-5);
  }
  // a phase lag of the whole motion: the centre at t = 0 moves back along the orbit
  std::complex<double> a, b;
  whirlFromCartesian(2.0 * std::exp(-I * 0.4), -2.0 * I * std::exp(-I * 0.4), a, b);  // forward circle
  const Orbit o = orbitFromWhirl(a, b);
  EXPECT_NEAR(o.phase, -0.4, 1e-14);
  EXPECT_NEAR(o.minor, 2.0, 1e-14);
}

TEST(DampedUnbalance, StationWithoutLateralForceCapabilityIsAnError) {
  const test::Jeffcott J;
  const RotorModel r = J.model(false);  // actions at stations 1 and 3 only
  auto el = test::element("euler_distributed");
  const LevelOne l1(r, *el, 1000.0);
  try {
    checkLoads(l1, unbalanceLoads({{1, 1e-4, 0.0}}, 100.0), "study: unbalance_response.stations");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("station 2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("valid stations: 1, 3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unbalance_response.stations"), std::string::npos) << msg;
  }
  // a moment at a force-only station
  EXPECT_THROW(checkLoads(l1, {{0, true, 1.0, 0.0}}, "test"), InputError);
  const auto b = test::linearBearing(test::params({{"k", "2e6"}, {"b", "1500"}}));
  const LevelTwo l2(l1, {{"left", 0, b.get()}, {"right", 2, b.get()}});
  EXPECT_THROW(forcedResponse(l2, 100.0, 100.0, unbalanceLoads({{1, 1e-4, 0.0}}, 100.0)), InputError);
}

// The bundled model through the `whirl` program: unbalance peak and damped mode against the
// closed forms of models/jeffcott_damped/README.md.
TEST(DampedCli, BundledJeffcottDamped) {
  const std::string out = std::string(WHIRL_BINARY_DIR) + "/tests/damped_cli_out";
  const std::string cmd = std::string(WHIRL_EXE) + " run " + WHIRL_SOURCE_DIR + "/models/jeffcott_damped/model.toml -o " +
                          out + " > " + out + ".log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto column = [&](const std::string& file, int row, int col) {
    std::ifstream in(out + "/" + file);
    std::string line;
    for (int i = 0; i <= row && std::getline(in, line);) ++i;
    std::stringstream ss(line);
    std::string cell;
    for (int c = 0; c <= col && std::getline(ss, cell, ','); ++c) {
    }
    return std::stod(cell);
  };
  // peaks: row 2 = the disk (station 3): speed, amplitude
  EXPECT_NEAR(column("unbalance_response_peaks.csv", 2, 1) / 1730.067687, 1.0, 1e-7);
  EXPECT_NEAR(column("unbalance_response_peaks.csv", 2, 3) / 4.566855407e-4, 1.0, 1e-8);
  // cross-check table (by column name): state-space |s| / 2pi and zeta against the cubic's root
  const whirl::test::CsvTable x(out + "/damped_modes_cross_check.csv");
  EXPECT_NEAR(x.number(0, "|s| / 2pi state_space [Hz]") / 28.830987607, 1.0, 1e-8);
  EXPECT_NEAR(x.number(0, "zeta state_space [-]") / 0.010976141, 1.0, 1e-6);
}
