// Model file, matrices and input validation of the isolated-mass analyses.
#include <gtest/gtest.h>

#include "IsolatorTestSupport.hpp"
#include "whirl/isolator/BaseInput.hpp"
#include "whirl/isolator/BasePsd.hpp"
#include "whirl/isolator/SixDofMatrices.hpp"
#include "whirl/isolator/TimeHistoryReader.hpp"

using namespace whirl;
using namespace whirl::isolator;
using namespace whirl::isolator::test;

namespace {

/// Irvine's closed-form stiffness matrix of four corner isolators, written from his equations of
/// motion (26)-(31) (the alpha-beta term as in eq. (30) and in his printed matrix), US units.
Matrix6d irvineStiffness(double kx, double ky, double kz, double a1, double a2, double b, double c1, double c2) {
  Matrix6d K = Matrix6d::Zero();
  K(0, 0) = 4 * kx;
  K(0, 4) = 2 * kx * (-c1 + c2);
  K(0, 5) = 4 * kx * b;
  K(1, 1) = 4 * ky;
  K(1, 3) = 2 * ky * (c1 - c2);
  K(1, 5) = 2 * ky * (-a1 + a2);
  K(2, 2) = 4 * kz;
  K(2, 3) = -4 * kz * b;
  K(2, 4) = 2 * kz * (a1 - a2);
  K(3, 3) = 2 * ky * (c1 * c1 + c2 * c2) + 4 * kz * b * b;
  K(3, 4) = 2 * kz * (-a1 + a2) * b;
  K(3, 5) = ky * (-a1 + a2) * (c1 - c2);
  K(4, 4) = 2 * kx * (c1 * c1 + c2 * c2) + 2 * kz * (a1 * a1 + a2 * a2);
  K(4, 5) = 2 * kx * (-c1 + c2) * b;
  K(5, 5) = 4 * kx * b * b + 2 * ky * (a1 * a1 + a2 * a2);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < i; ++j) K(i, j) = K(j, i);
  return K;
}

Matrix6d toUsStiffness(const Matrix6d& K) {
  Matrix6d out = K;
  // rows/cols 0-2 translations (in), 3-5 rotations (rad): lbf/in, lbf, lbf*in
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) out(i, j) = K(i, j) / kLbf * std::pow(kInch, (i < 3 ? 1 : 0) + (j < 3 ? 1 : 0) - 1);
  return out;
}

std::string modelText(const std::string& body, const std::string& isolators, const std::string& extra = "") {
  return "[model]\nkind = \"isolated_mass\"\nunits = \"us\"\ngravity = 386.0\n[body]\n" + body + "\n" + isolators +
         "\n" + extra;
}
const std::string kBody = "mass = 4.28\ninertia = [44.9, 39.9, 18.8]";

std::string isoText(double x, double y, double z, const std::string& more = "") {
  std::ostringstream os;
  os << "[[isolator]]\nposition = [" << x << ", " << y << ", " << z << "]\nstiffness = 80.0\n" << more << "\n";
  return os.str();
}

}  // namespace

TEST(IsolatorModel, AppendixAFileReadsInSI) {
  const auto f = readIsolatedMassFile(appendixAPath());
  const IsolatedMassModel& m = f.model;
  // mass 4.28 lb (weight) with g = 386 in/s^2 -> 4.28 / 386 lbf*s^2/in
  EXPECT_NEAR(m.mass, 4.28 * kLbm, 1e-14);
  EXPECT_NEAR(m.inertia(0, 0), 44.9 * kLbm * kInch * kInch, 1e-15);
  EXPECT_NEAR(m.inertia(2, 2), 18.8 * kLbm * kInch * kInch, 1e-15);
  ASSERT_EQ(m.isolators.size(), 4u);
  EXPECT_NEAR(m.isolators[0].position.x(), -6.18 * kInch, 1e-15);
  EXPECT_NEAR(m.isolators[2].position.x(), -2.68 * kInch, 1e-15);  // +a2 with a2 = -2.68 (overhang)
  EXPECT_NEAR(m.isolators[0].position.y(), -3.85 * kInch, 1e-15);
  EXPECT_NEAR(m.isolators[1].stiffness.z(), 80.0 * kLbf / kInch, 1e-9);
  ASSERT_EQ(m.modal_damping.ratios.size(), 1u);
  EXPECT_DOUBLE_EQ(m.modal_damping.ratios[0], 0.08);
  EXPECT_FALSE(f.study.empty());
}

TEST(IsolatorModel, FourCornersEqualIrvineClosedFormStiffness) {
  // general dimensions (c1 != c2, different axis stiffnesses) exercise every closed-form term
  FourCornerLayout L;
  const double a1 = 6.18, a2 = -2.68, b = 3.85, c1 = 3.0, c2 = 1.7, kx = 80, ky = 95, kz = 60;
  L.a1 = a1 * kInch;
  L.a2 = a2 * kInch;
  L.b = b * kInch;
  L.c1 = c1 * kInch;
  L.c2 = c2 * kInch;
  L.stiffness = Vector3d(kx, ky, kz) * (kLbf / kInch);
  IsolatedMassModel m = appendixAModel();
  m.isolators = fourCornerIsolators(L);
  const Matrix6d K = toUsStiffness(stiffnessMatrix(m));
  const Matrix6d ref = irvineStiffness(kx, ky, kz, a1, a2, b, c1, c2);
  EXPECT_LT((K - ref).cwiseAbs().maxCoeff(), 1e-10 * ref.cwiseAbs().maxCoeff()) << K << "\n\n" << ref;
}

TEST(IsolatorModel, AppendixAMatricesMatchIrvinePrint) {
  // Irvine's printout (1.0e+04 * ...) of the Appendix A stiffness matrix, 4 decimals
  const Matrix6d K = toUsStiffness(appendixA().K()) / 1e4;
  const double tol = 0.5e-4;  // half a unit of the last printed digit
  EXPECT_NEAR(K(0, 0), 0.0320, tol);
  EXPECT_NEAR(K(0, 5), 0.1232, tol);
  EXPECT_NEAR(K(1, 5), -0.1418, tol);
  EXPECT_NEAR(K(2, 3), -0.1232, tol);
  EXPECT_NEAR(K(2, 4), 0.1418, tol);
  EXPECT_NEAR(K(3, 3), 0.7623, tol);
  EXPECT_NEAR(K(3, 4), -0.5458, tol);
  EXPECT_NEAR(K(4, 4), 1.0140, tol);
  EXPECT_NEAR(K(5, 5), 1.2003, tol);
  // mass matrix in lbf*s^2/in and lbf*s^2*in: 0.0111, 0.116, 0.1034, 0.0487
  const Matrix6d M = appendixA().M();
  EXPECT_NEAR(M(0, 0) / kSlinch, 0.0111, 0.5e-4);
  EXPECT_NEAR(M(3, 3) / (kSlinch * kInch * kInch), 0.116, 0.5e-3);
  EXPECT_NEAR(M(4, 4) / (kSlinch * kInch * kInch), 0.1034, 0.5e-4);
  EXPECT_NEAR(M(5, 5) / (kSlinch * kInch * kInch), 0.0487, 0.5e-4);
}

TEST(IsolatorModel, EqualC1C2DecouplesXYThetaFromZAlphaBeta) {
  const SixDofSystem& s = appendixA();  // c1 = c2 = 3 in
  const int g1[3] = {0, 1, 5}, g2[3] = {2, 3, 4};
  for (int i : g1)
    for (int j : g2) {
      EXPECT_EQ(s.K()(i, j), 0.0) << i << "," << j;
      EXPECT_EQ(s.M()(i, j), 0.0);
    }
  // every mode lives in one group only
  for (int r = 0; r < 6; ++r) {
    double n1 = 0, n2 = 0;
    for (int i : g1) n1 += std::fabs(s.modes().shapes(i, r));
    for (int j : g2) n2 += std::fabs(s.modes().shapes(j, r));
    EXPECT_TRUE(n1 == 0.0 || n2 == 0.0) << "mode " << r + 1 << " couples the groups";
  }
}

TEST(IsolatorModel, NIsolatorAssemblyIsGeneral) {
  // eight isolators of half stiffness at the same corners, described from a shifted model frame,
  // equal the four-corner model
  const IsolatedMassModel& base = appendixAModel();
  IsolatedMassModel m = base;
  const Vector3d shift(0.1, -0.25, 0.05);  // m: CG position in the new frame
  m.cg = shift;
  m.isolators.clear();
  for (const auto& iso : base.isolators) {
    for (int copy = 0; copy < 2; ++copy) {
      Isolator half = iso;
      half.position = iso.position + shift;
      half.stiffness = 0.5 * iso.stiffness;
      m.isolators.push_back(half);
    }
  }
  EXPECT_LT((stiffnessMatrix(m) - stiffnessMatrix(base)).cwiseAbs().maxCoeff(), 1e-9 * base.isolators[0].stiffness[0]);
  const SixDofSystem s(m);
  for (int r = 0; r < 6; ++r) EXPECT_NEAR(s.modes().frequencyHz(r), appendixA().modes().frequencyHz(r), 1e-10);
}

TEST(IsolatorModel, RotationalStiffnessEntersTheRotationBlock) {
  IsolatedMassModel m = appendixAModel();
  const Matrix6d K0 = stiffnessMatrix(m);
  m.isolators[1].rotational_stiffness = Vector3d(10.0, 20.0, 30.0);
  Matrix6d d = stiffnessMatrix(m) - K0;
  EXPECT_NEAR(d(3, 3), 10.0, 1e-9);
  EXPECT_NEAR(d(4, 4), 20.0, 1e-9);
  EXPECT_NEAR(d(5, 5), 30.0, 1e-9);
  d.bottomRightCorner<3, 3>().diagonal().setZero();
  EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(IsolatorModel, TooFewIsolatorsLeaveARigidBodyMode) {
  const std::string two = isoText(-3, -3.85, 0) + isoText(3, -3.85, 0);
  expectError<InputError>([&] { SixDofSystem(readIsolatedMassText(modelText(kBody, two), "two.toml").model); },
                          {"two.toml", "do not restrain the body", "rigid-body motion", "at least three isolators"});
  const std::string one = isoText(0, -3.85, 0);
  expectError<InputError>([&] { SixDofSystem(readIsolatedMassText(modelText(kBody, one), "one.toml").model); },
                          {"one.toml", "do not restrain"});
}

TEST(IsolatorModel, CollinearIsolatorsLeaveARotationFree) {
  // three isolators on a line parallel to x: rotation about that line is free
  const std::string line = isoText(-4, -3.85, 1) + isoText(0, -3.85, 1) + isoText(5, -3.85, 1);
  expectError<InputError>([&] { SixDofSystem(readIsolatedMassText(modelText(kBody, line), "line.toml").model); },
                          {"line.toml", "do not restrain", "rx"});
  // the same line with rotational stiffness is restrained
  const std::string held = isoText(-4, -3.85, 1, "rotational_stiffness = [500.0, 0.0, 0.0]") +
                           isoText(0, -3.85, 1) + isoText(5, -3.85, 1);
  EXPECT_NO_THROW(SixDofSystem(readIsolatedMassText(modelText(kBody, held), "held.toml").model));
  // three non-collinear isolators are enough
  const std::string tri = isoText(-4, -3.85, -2) + isoText(4, -3.85, -2) + isoText(0, -3.85, 3);
  EXPECT_NO_THROW(SixDofSystem(readIsolatedMassText(modelText(kBody, tri), "tri.toml").model));
}

TEST(IsolatorModel, BadInputNamesFileLineKeyAndValidValues) {
  const std::string four = isoText(-3, -3.85, -3) + isoText(3, -3.85, -3) + isoText(-3, -3.85, 3) + isoText(3, -3.85, 3);
  expectError<InputError>([&] { readIsolatedMassText(modelText("mass = -4.28\ninertia = [44.9, 39.9, 18.8]", four), "neg.toml"); },
                          {"neg.toml:6", "body.mass", "-4.28", "must be positive"});
  expectError<InputError>([&] { readIsolatedMassText(modelText(kBody + "\ncolour = \"red\"", four), "key.toml"); },
                          {"key.toml:8", "unknown key 'body.colour'", "valid: mass, inertia"});
  expectError<InputError>(
      [&] { readIsolatedMassText("[model]\nkind = \"isolated_mass\"\nunits = \"metric\"\n", "u.toml"); },
      {"u.toml:3", "model.units", "metric", "valid: us, si"});
  expectError<InputError>([&] { readIsolatedMassText("[model]\nunits = \"us\"\n[body]\nmass = 1\n", "k.toml"); },
                          {"k.toml", "model.kind", "valid: isolated_mass"});
  expectError<InputError>(
      [&] {
        readIsolatedMassText(modelText("mass = 4.28\ninertia_tensor = [[1, 0, 0], [0, 1, 0], [0, 0, -1]]", four), "t.toml");
      },
      {"t.toml", "inertia_tensor", "positive definite"});
  expectError<InputError>([&] { readIsolatedMassText(modelText(kBody, four, "[damping]\nratio = 1.2\n"), "d.toml"); },
                          {"d.toml", "damping.ratio", "1.2", "0 <= ratio < 1"});
  expectError<InputError>([&] { readIsolatedMassText(modelText(kBody, four, "[damping]\nratios = [0.1, 0.2]\n"), "d6.toml"); },
                          {"d6.toml", "damping.ratios", "six values"});
  expectError<InputError>([&] { readIsolatedMassText(modelText(kBody, isoText(0, 0, 0, "damping = [-1, 0, 0]")), "c.toml"); },
                          {"c.toml", "isolator[1].damping", "must be >= 0"});
  expectError<InputError>([&] { readIsolatedMassText(modelText(kBody, ""), "none.toml"); }, {"none.toml", "no isolators"});
}

TEST(IsolatorModel, QualityFactorGivesRatio) {
  const std::string four = isoText(-3, -3.85, -3) + isoText(3, -3.85, -3) + isoText(-3, -3.85, 3) + isoText(3, -3.85, 3);
  const auto f = readIsolatedMassText(modelText(kBody, four, "[damping]\nq = 6.25\n"), "q.toml");
  ASSERT_EQ(f.model.modal_damping.ratios.size(), 1u);
  EXPECT_DOUBLE_EQ(f.model.modal_damping.ratios[0], 0.08);
}

TEST(IsolatorModel, StudyTablesAreFlattened) {
  const auto f = readIsolatedMassFile(appendixAPath());
  bool run = false, psd = false;
  for (const auto& e : f.study) {
    if (e.key == "analysis.run") {
      run = true;
      EXPECT_EQ(e.value, "modes, transmissibility, sine, random, half_sine, static");
    }
    if (e.key == "random.psd") {
      psd = true;
      EXPECT_EQ(e.value, "20, 0.01, 80, 0.04, 350, 0.04, 2000, 0.007");
      EXPECT_NE(e.origin.find("model.toml:"), std::string::npos);
    }
  }
  EXPECT_TRUE(run);
  EXPECT_TRUE(psd);
}

TEST(IsolatorModel, PsdTableWithUnsortedFrequenciesIsAnError) {
  expectError<InputError>([] { BasePsd({20, 350, 80, 2000}, {0.01, 0.04, 0.04, 0.007}, "study.ini: key random.psd"); },
                          {"study.ini: key random.psd", "frequencies must increase strictly", "point 3 (80 Hz)",
                           "point 2 (350 Hz)"});
  expectError<InputError>([] { BasePsd({20, 80}, {0.01, 0.0}, "psd"); }, {"psd", "point 2", "must be positive"});
  expectError<InputError>([] { BasePsd({20}, {0.01}, "psd"); }, {"at least two"});
}

TEST(IsolatorModel, TimeHistoryWithNonIncreasingTimeIsAnError) {
  expectError<InputError>([] { parseTimeHistory("time,accel\n0, 0\n0.001, 5\n0.001, 3\n", "pyro.csv", 1.0); },
                          {"pyro.csv:4", "time must increase strictly", "0.001"});
  expectError<InputError>([] { parseTimeHistory("0 0\n0.002 1\n0.001 2\n", "back.csv", 1.0); },
                          {"back.csv:3", "0.001 follows 0.002", "time [s]"});
  expectError<InputError>([] { parseTimeHistory("0, 0\n0.001, abc\n", "bad.csv", 1.0); },
                          {"bad.csv:2", "expected two numbers"});
  expectError<InputError>([] { parseTimeHistory("# only\n0, 1\n", "one.csv", 1.0); }, {"one.csv", "at least two rows"});
  expectError<InputError>([] { parseTimeHistory("0, 0\n0.001, inf\n", "inf.csv", 1.0); },
                          {"inf.csv:2", "column 'acceleration' value 'inf' is not a finite number"});
  expectError<InputError>([] { BaseInput::piecewiseLinear({0.0, 0.2, 0.1}, {0, 1, 2}, "rec"); },
                          {"rec", "sample 3", "increase strictly"});
  // a header, comments and mixed separators are fine; the factor converts the unit
  const auto h = parseTimeHistory("# pyro\ntime [s]; accel [G]\n0;0\n0.001\t2\n0.002 ,-1\n", "ok.csv", 2.0);
  ASSERT_EQ(h.time.size(), 3u);
  EXPECT_DOUBLE_EQ(h.accel[1], 4.0);
}

TEST(IsolatorModel, SiModelFileGivesTheSameSystem) {
  // Appendix A written in SI (kg, kg*m^2, m, N/m; gravity only matters for G outputs)
  std::ostringstream os;
  os.precision(17);
  const double m = 4.28 * kLbm, J = kLbm * kInch * kInch, k = 80.0 * kLbf / kInch;
  os << "[model]\nkind = \"isolated_mass\"\nunits = \"si\"\ngravity = " << kGravity << "\n[body]\nmass = " << m
     << "\ninertia = [" << 44.9 * J << ", " << 39.9 * J << ", " << 18.8 * J << "]\n[four_corner]\na1 = " << 6.18 * kInch
     << "\na2 = " << -2.68 * kInch << "\nb = " << 3.85 * kInch << "\nc1 = " << 3.0 * kInch << "\nc2 = " << 3.0 * kInch
     << "\nstiffness = " << k << "\n[damping]\nratio = 0.08\n";
  const SixDofSystem si(readIsolatedMassText(os.str(), "si.toml").model);
  for (int r = 0; r < 6; ++r) EXPECT_NEAR(si.modes().frequencyHz(r), appendixA().modes().frequencyHz(r), 1e-12 * 100.0);
  EXPECT_LT((si.K() - appendixA().K()).cwiseAbs().maxCoeff(), 1e-9 * appendixA().K().cwiseAbs().maxCoeff());
  EXPECT_LT((si.M() - appendixA().M()).cwiseAbs().maxCoeff(), 1e-15);
}
