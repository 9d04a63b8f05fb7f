// Campbell diagram: mode identity through crossings, against the closed form of a Jeffcott
// rotor whose disk is long (its conical mode starts below the bouncing mode and crosses it).
#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include <algorithm>
#include <cmath>

#include "whirl/rotor/Campbell.hpp"
#include "whirl/io/ModelReader.hpp"

using namespace whirl;
using whirl::test::kPi;

TEST(Campbell, CrossingCurvesKeepTheirIdentityAndMatchTheClosedForm) {
  const double L = 0.8, d = 0.04, E = 2.1e11, k = 3.5e7, m = 45.0, Jt = 11.0, Ip = 16.0;
  RotorModel model = test::uniformShaft(L, d, 2, E);
  for (auto& s : model.segments) s.mass_outer_diameter = 0.0;  // massless shaft
  model.bodies.push_back(RigidBody{"disk", 1, m, Ip, Jt, 0.0});
  model.bearings.push_back(BearingSpec{"left", 0, "linear", test::params({{"k", std::to_string(k)}}), "test", {}, std::nullopt});
  model.bearings.push_back(BearingSpec{"right", 2, "linear", test::params({{"k", std::to_string(k)}}), "test", {}, std::nullopt});
  const auto bearings = test::makeBearings(model);
  auto el = test::element("euler_distributed", test::params({{"rotary_correction", "false"}}));
  // closed form: bouncing sqrt(k_eff/m) at any speed; conical -nu^2 Jt + s nu Omega Ip + k_theta = 0
  const double EI = E * kPi * std::pow(d, 4) / 64;
  const double k_eff = 1.0 / (L * L * L / (48 * EI) + 1.0 / (2 * k));
  const double k_theta = 1.0 / (L / (12 * EI) + 2.0 / (k * L * L));
  const double bounce = std::sqrt(k_eff / m);
  auto conical = [&](double spin, double s) {
    return (s * spin * Ip + std::sqrt(spin * spin * Ip * Ip + 4 * Jt * k_theta)) / (2 * Jt);
  };
  ASSERT_LT(conical(0.0, 1.0), bounce);  // the conical curve starts below and must cross
  CampbellRequest rq;
  for (int i = 0; i <= 12; ++i) rq.speeds.push_back(i * 2 * kPi * 10.0);  // 0 .. 7200 rpm
  rq.nu_min = 2 * kPi * 1.0;
  rq.nu_max = 2 * kPi * 400.0;
  rq.points = 20;
  rq.modes = 2;
  const CampbellResult r = campbellDiagram(model, *el, bearings.view, *test::search("newton"), rq);
  ASSERT_EQ(r.curves.size(), 4u);
  for (const auto& w : r.warnings) ADD_FAILURE() << w;
  bool crossed = false;
  for (const auto& c : r.curves) {
    const double s = sign(c.sense);
    for (std::size_t i = 0; i < rq.speeds.size(); ++i) {
      const double ref = c.mode == 1 ? conical(rq.speeds[i], s) : bounce;
      EXPECT_NEAR(c.frequency[i] / ref, 1.0, 1e-9) << name(c.sense) << " mode " << c.mode << " speed " << i;
      if (c.sense == Whirl::Forward && c.mode == 1 && c.frequency[i] > bounce) crossed = true;
    }
  }
  EXPECT_TRUE(crossed);
  // order-line crossings: the forward 1x line meets only the bouncing mode (I_p > J_t: the
  // conical mode never reaches the speed line); the backward one meets both
  std::vector<double> fwd, bwd;
  for (const auto& x : r.crossings) (x.sense == Whirl::Forward ? fwd : bwd).push_back(x.spin);
  ASSERT_EQ(fwd.size(), 1u);
  EXPECT_NEAR(fwd[0] / bounce, 1.0, 1e-9);
  ASSERT_EQ(bwd.size(), 2u);
  EXPECT_NEAR(bwd[0] / std::sqrt(k_theta / (Jt + Ip)), 1.0, 1e-9);
  EXPECT_NEAR(bwd[1] / bounce, 1.0, 1e-9);
}

namespace {

/// The benchmark's Campbell case (docs/performance.md): the sample rotor, 6 + 6 curves, 50 speeds.
CampbellRequest sampleRotorRequest(double nu_max) {
  CampbellRequest rq;
  for (int i = 0; i < 50; ++i) rq.speeds.push_back(2 * kPi * (10.0 + 5.0 * i));  // 600 .. 15300 rpm
  rq.nu_min = 2 * kPi * 10.0;
  rq.nu_max = nu_max;
  rq.points = 12;
  rq.modes = 6;
  return rq;
}

/// Natural frequencies at every speed by independent searches (no continuation), per sense.
std::vector<std::vector<double>> independentRoots(const RotorModel& m, const ElementTransfer& el,
                                                  const std::vector<const BearingImpedance*>& bearings,
                                                  const CampbellRequest& rq, Whirl sense) {
  std::vector<std::vector<double>> out;
  for (double spin : rq.speeds) {
    NaturalFrequencyRequest nq;
    nq.speeds = {spin};
    nq.nu_min = rq.nu_min;
    nq.nu_max = rq.nu_max;
    nq.points = 60;
    nq.forward = sense == Whirl::Forward;
    nq.backward = !nq.forward;
    nq.shapes = false;
    std::vector<double> roots;
    for (const auto& mode : naturalFrequencies(m, el, bearings, *test::search("newton"), nq)) roots.push_back(mode.frequency);
    out.push_back(roots);
  }
  return out;
}

}  // namespace

// The Campbell diagram brackets each root around its extrapolation from the previous speeds;
// the root count over the whole window must still make it find exactly what an independent
// search finds at every speed (and only that).
TEST(Campbell, ContinuationFindsWhatIndependentSearchesFind) {
  const RotorModel m = readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml");
  auto el = test::element("euler_distributed");
  auto bearings = test::makeBearings(m);
  const CampbellRequest rq = sampleRotorRequest(2 * kPi * 1500.0);
  const CampbellResult r = campbellDiagram(m, *el, bearings.view, *test::search("newton"), rq);
  for (const auto& w : r.warnings) ADD_FAILURE() << w;
  ASSERT_EQ(r.curves.size(), 12u);
  for (Whirl sense : {Whirl::Forward, Whirl::Backward}) {
    const auto ref = independentRoots(m, *el, bearings.view, rq, sense);
    for (std::size_t k = 0; k < rq.speeds.size(); ++k) {
      std::vector<double> got;
      for (const auto& c : r.curves)
        if (c.sense == sense) got.push_back(c.frequency[k]);
      std::sort(got.begin(), got.end());
      // the window holds 6 modes of each sense at the first speed; a 7th backward mode enters
      // it from above at 12600 rpm (it is above the six followed)
      ASSERT_EQ(ref[k].size(), sense == Whirl::Backward && k >= 35 ? 7u : 6u) << name(sense) << " speed " << k;
      for (std::size_t i = 0; i < 6; ++i)  // both searches stop at 1e-12 relative
        EXPECT_NEAR(got[i] / ref[k][i], 1.0, 1e-11) << name(sense) << " speed " << k << " mode " << i + 1;
    }
  }
}

// A mode that leaves the window changes the number of roots: the continuation restarts its
// history, the remaining curves are still found exactly and the lost one is reported.
TEST(Campbell, ModeLeavingTheWindowIsReportedAndTheOthersStayExact) {
  const RotorModel m = readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml");
  auto el = test::element("euler_distributed");
  auto bearings = test::makeBearings(m);
  const CampbellRequest rq = sampleRotorRequest(6650.0);  // forward mode 6 rises through it
  const CampbellResult r = campbellDiagram(m, *el, bearings.view, *test::search("newton"), rq);
  const auto ref = independentRoots(m, *el, bearings.view, rq, Whirl::Forward);
  ASSERT_EQ(ref.front().size(), 6u);
  ASSERT_EQ(ref.back().size(), 5u);
  bool reported = false;
  for (const auto& w : r.warnings) reported = reported || w.find("forward mode 6 not found") != std::string::npos;
  EXPECT_TRUE(reported);
  for (const auto& c : r.curves) {
    if (c.sense != Whirl::Forward) continue;
    for (std::size_t k = 0; k < rq.speeds.size(); ++k) {
      if (c.mode == 6 && ref[k].size() == 5) {
        EXPECT_TRUE(std::isnan(c.frequency[k])) << "speed " << k;
        continue;
      }
      ASSERT_LT(std::size_t(c.mode - 1), ref[k].size());
      EXPECT_NEAR(c.frequency[k] / ref[k][std::size_t(c.mode - 1)], 1.0, 1e-11) << "mode " << c.mode << " speed " << k;
    }
  }
}
