#include "BallBearing.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

#include <Eigen/LU>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/search/RootTools.hpp"

namespace whirl::plugins::ball {

namespace {

constexpr double kPi = 3.14159265358979323846;
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

std::string fmt(double v) { return significant(v, 6); }

/// Contact force Q(|d| - r0) d/|d| with Q = K delta^1.5, and its Jacobian.
Vec2 contact(const Vec2& d, double K, double r0, Mat2* J) {
  const double L = d.norm(), delta = L - r0;
  if (!(delta > 0.0)) {
    if (J) J->setZero();
    return Vec2::Zero();
  }
  const double sq = std::sqrt(delta), Q = K * delta * sq, dQ = 1.5 * K * sq;
  const Vec2 n = d / L;
  if (J) *J = dQ * n * n.transpose() + (Q / L) * (Mat2::Identity() - n * n.transpose());
  return Q * n;
}

}  // namespace

HertzContact hertzContact(double A, double B, double Estar) {
  if (!(A > 0.0 && B >= A))
    throw InputError("ball bearing: relative curvatures " + fmt(A) + ", " + fmt(B) +
                     " 1/m do not form a point contact (groove conformity must exceed 0.5)");
  HertzContact h;
  double t = 1.0;  // b/a
  if (B / A > 1.0 + 1e-9) {
    // B/A = (E/t^2 - K)/(K - E), e^2 = 1 - t^2; decreasing in t from infinity (t -> 0) to 1
    auto ratio = [&](double tt) {
      const double e = std::sqrt(1.0 - tt * tt);
      const double Kk = std::comp_ellint_1(e), Ee = std::comp_ellint_2(e);
      return (Ee / (tt * tt) - Kk) / (Kk - Ee) - B / A;
    };
    const double lo = 1e-6, hi = 1.0 - 1e-7;
    const double rlo = ratio(lo), rhi = ratio(hi);
    if (!(rlo > 0.0)) throw InputError("ball bearing: contact too elongated (curvature ratio " + fmt(B / A) + ")");
    t = rhi >= 0.0 ? hi : brentRoot(ratio, lo, hi, rlo, rhi, 1e-15).first;
  }
  const double e2 = 1.0 - t * t, e = std::sqrt(e2);
  const double Kk = std::comp_ellint_1(e), Ee = std::comp_ellint_2(e);
  // (K - E)/e^2 -> pi/4 as e -> 0
  const double ke = e2 > 1e-8 ? (Kk - Ee) / e2 : 0.25 * kPi * (1.0 + 0.375 * e2);
  const double a = std::cbrt(3.0 * ke / (2.0 * kPi * A * Estar));  // at Q = 1 N
  const double delta = 3.0 * Kk / (2.0 * kPi * a * Estar);          // at Q = 1 N
  h.stiffness_constant = std::pow(delta, -1.5);
  h.ellipticity = 1.0 / t;
  h.semi_major_per_load = a;
  return h;
}

BallBearingModel::BallBearingModel(const BallGeometry& g) : g_(g) {
  const double D = g.ball_diameter;
  if (g.balls < 3) throw InputError("ball_bearing: 'balls' = " + std::to_string(g.balls) + " must be >= 3");
  if (!(D > 0.0)) throw InputError("ball_bearing: 'ball_diameter' must be > 0");
  if (!(g.pitch_diameter > D))
    throw InputError("ball_bearing: 'pitch_diameter' = " + fmt(g.pitch_diameter) + " m must exceed the ball diameter " +
                     fmt(D) + " m");
  if (g.balls * D >= kPi * g.pitch_diameter)
    throw InputError("ball_bearing: " + std::to_string(g.balls) + " balls of " + fmt(D) +
                     " m do not fit on the pitch circle");
  for (double f : {g.inner_conformity, g.outer_conformity})
    if (!(f > 0.5 && f < 1.0))
      throw InputError("ball_bearing: race conformity " + fmt(f) + " must be in (0.5, 1) (groove radius / ball diameter)");
  if (g.contact_angle > 0.0 && g.diametral_clearance > 0.0)
    throw InputError("ball_bearing: give either 'contact_angle_deg' (angular contact) or 'diametral_clearance' "
                     "(deep groove), not both");
  if (!(g.elastic_modulus > 0.0) || !(g.poisson >= 0.0 && g.poisson < 0.5) || !(g.density >= 0.0))
    throw InputError("ball_bearing: elastic_modulus > 0, poisson in [0, 0.5), ball_density >= 0 required");
  A0_ = (g.inner_conformity + g.outer_conformity - 1.0) * D;
  if (!(g.diametral_clearance < 2.0 * A0_))
    throw InputError("ball_bearing: diametral_clearance " + fmt(g.diametral_clearance) + " m exceeds 2 (f_i + f_o - 1) D = " +
                     fmt(2.0 * A0_) + " m");
  const double ca = std::cos(g.contact_angle);
  if (g.contact_angle > 0.0) {
    a1_ = A0_ * std::sin(g.contact_angle);
    a2_ = A0_ * ca;
  } else {
    a1_ = 0.0;
    a2_ = A0_ - 0.5 * g.diametral_clearance;
  }
  ri_ = (g.inner_conformity - 0.5) * D;
  ro_ = (g.outer_conformity - 0.5) * D;
  Ri_ = 0.5 * g.pitch_diameter + ri_ * ca;
  mass_ = g.density * kPi * D * D * D / 6.0;
  const double Estar = g.elastic_modulus / (2.0 * (1.0 - g.poisson * g.poisson));
  const double gamma = D * ca / g.pitch_diameter;
  // principal relative curvatures (half the curvature sums): transverse (groove) and rolling
  inner_ = hertzContact(0.5 * (2.0 - 1.0 / g.inner_conformity) / D, 1.0 / (D * (1.0 - gamma)), Estar);
  outer_ = hertzContact(0.5 * (2.0 - 1.0 / g.outer_conformity) / D, 1.0 / (D * (1.0 + gamma)), Estar);
}

double BallBearingModel::centrifugalForce(double spin) const {
  // cage (ball orbit) speed for a rotating inner ring: (Omega/2)(1 - D cos(alpha0)/d_m)
  const double wc = 0.5 * spin * (1.0 - g_.ball_diameter * std::cos(g_.contact_angle) / g_.pitch_diameter);
  return 0.5 * mass_ * g_.pitch_diameter * wc * wc;
}

bool BallBearingModel::innerContact(const Vec2& A, double Fc) const {
  if (Fc > 0.0) {
    const Vec2 V(0.0, ro_ + std::pow(Fc / outer_.stiffness_constant, 2.0 / 3.0));
    return (A - V).norm() > ri_;  // else resting on the outer race only
  }
  return A.norm() > ri_ + ro_;  // else unloaded
}

Vec2 BallBearingModel::ballCentre(int j, const Vec2& A, double Fc, Mat2& Ji, Mat2& Jo) const {
  const double Ki = inner_.stiffness_constant, Ko = outer_.stiffness_constant;
  Vec2 V;
  {
    const double total = std::max(A.norm() - ri_ - ro_, 1e-12 * g_.ball_diameter);
    const double dout = total / (1.0 + std::pow(Ko / Ki, 2.0 / 3.0));
    V = A.normalized() * (ro_ + dout);
  }
  auto residual = [&](const Vec2& v, Mat2* Jg) {
    const Vec2 g = contact(A - v, Ki, ri_, &Ji) - contact(v, Ko, ro_, &Jo) + Vec2(0.0, Fc);
    if (Jg) *Jg = -Ji - Jo;
    return g;
  };
  Mat2 Jg;
  Vec2 g = residual(V, &Jg);
  bool converged = false;
  for (int it = 0; it < 100; ++it) {
    const double scale = contact(V, Ko, ro_, nullptr).norm() + Fc + 1e-300;
    const Vec2 step = -Jg.fullPivLu().solve(g);
    // Converged: the residual is small against the contact loads (quadratic convergence: one
    // more step reaches round-off), or the Newton step is at the round-off level of the ball
    // position. The latter is the only reachable test for a ball whose contact deflections
    // are tiny against the groove radii (a ball at the edge of the load zone, a very light
    // load): delta is a difference of lengths ~ r_i, so its forces carry a relative round-off
    // ~ eps r_i / delta that no iteration removes.
    const double roundoff = 64.0 * std::numeric_limits<double>::epsilon() * (A.norm() + ro_);
    if (g.norm() <= 1e-9 * scale || step.norm() <= roundoff) {
      V += step;
      g = residual(V, &Jg);
      converged = true;
      break;
    }
    double lambda = 1.0;
    for (int ls = 0; ls < 40; ++ls) {
      Mat2 Jt;
      const Vec2 gt = residual(V + lambda * step, &Jt);
      if (gt.norm() < g.norm() || ls == 39) {
        V += lambda * step;
        g = gt;
        Jg = Jt;
        break;
      }
      lambda *= 0.5;
    }
  }
  if (!converged)
    throw NumericalError("ball_bearing: ball equilibrium did not converge (ball " + std::to_string(j) + ", residual " +
                         fmt(g.norm()) + " N, A = " + fmt(A(0)) + ", " + fmt(A(1)) + " m)");
  residual(V, nullptr);  // Ji, Jo at the solution
  return V;
}

Vec5 BallBearingModel::loads(const Vec5& q, double spin, Mat5* stiffness, std::vector<BallState>* balls) const {
  const double Fc = centrifugalForce(spin);
  const double Ki = inner_.stiffness_constant, Ko = outer_.stiffness_constant;
  Vec5 P = Vec5::Zero();
  if (stiffness) stiffness->setZero();
  if (balls) balls->assign(std::size_t(g_.balls), BallState{});
  for (int j = 0; j < g_.balls; ++j) {
    const double psi = 2.0 * kPi * j / g_.balls, c = std::cos(psi), s = std::sin(psi);
    // curvature-centre offset (axial, radial) of the inner groove from the outer groove
    const Vec2 A(a1_ + q(2) - Ri_ * (q(3) * c + q(4) * s), a2_ + q(0) * c + q(1) * s);
    Eigen::Matrix<double, 2, 5> T;
    T << 0, 0, 1, -Ri_ * c, -Ri_ * s, c, s, 0, 0, 0;
    if (!innerContact(A, Fc)) continue;
    Mat2 Ji, Jo;
    const Vec2 V = ballCentre(j, A, Fc, Ji, Jo);
    const Vec2 f = contact(A - V, Ki, ri_, nullptr);
    P += T.transpose() * f;
    if (stiffness) {
      const Mat2 sum = Ji + Jo;
      if (std::fabs(sum.determinant()) > 1e-30 * (sum.squaredNorm() + 1e-300)) {
        const Mat2 k = Ji * sum.fullPivLu().solve(Jo);
        *stiffness += T.transpose() * (0.5 * (k + k.transpose())) * T;
      }
    }
    if (balls) {
      BallState& b = (*balls)[std::size_t(j)];
      const Vec2 di = A - V;
      b.inner_load = f.norm();
      b.outer_load = contact(V, Ko, ro_, nullptr).norm();
      b.inner_angle = std::atan2(di(0), di(1));
      b.outer_angle = std::atan2(V(0), V(1));
    }
  }
  return P;
}

BallEquilibrium BallBearingModel::solve(double Fr, double Fa, double spin, bool fixed_axial) const {
  if (!(Fr >= 0.0) || !(Fa >= 0.0)) throw InputError("ball_bearing: loads must be >= 0");
  if (Fr == 0.0 && Fa == 0.0)
    throw InputError("ball_bearing: needs radial_load > 0 or axial_preload > 0 (an unloaded Hertzian contact has no stiffness)");
  Vec5 q = Vec5::Zero();
  auto component = [&](int k, double target, double spin_now) {
    auto r = [&](double v) {
      Vec5 t = q;
      t(k) = v;
      return loads(t, spin_now)(k) - target;
    };
    double lo = 0.0, hi = 1e-9;
    double rlo = r(lo), rhi = r(hi);
    for (int it = 0; rhi < 0.0 && it < 200; ++it) {
      lo = hi;
      rlo = rhi;
      hi *= 2.0;
      rhi = r(hi);
    }
    if (rhi < 0.0) throw NumericalError("ball_bearing: cannot bracket the ring displacement");
    q(k) = rlo >= 0.0 ? lo : brentRoot(r, lo, hi, rlo, rhi, 1e-16).first;
  };
  // axial position: from the preload (at standstill for a fixed axial position)
  if (Fa > 0.0) component(2, Fa, fixed_axial ? 0.0 : spin);
  if (fixed_axial && Fr > 0.0 && Fa > 0.0) {  // preload set at standstill with the radial load on
    for (int it = 0; it < 50; ++it) {
      const double z = q(2);
      component(0, Fr, 0.0);
      component(2, Fa, 0.0);
      if (std::fabs(q(2) - z) <= 1e-13 * std::fabs(z)) break;
    }
  }
  if (Fr > 0.0) component(0, Fr, spin);
  // joint Newton on (x, z) when both are free
  const bool z_free = !fixed_axial && Fa > 0.0;
  if (z_free && Fr > 0.0) {
    for (int it = 0; it < 50; ++it) {
      Mat5 K;
      const Vec5 P = loads(q, spin, &K);
      const Vec2 res(P(0) - Fr, P(2) - Fa);
      if (res.norm() <= 1e-12 * (Fr + Fa)) break;
      Mat2 J;
      J << K(0, 0), K(0, 2), K(2, 0), K(2, 2);
      const Vec2 step = -J.fullPivLu().solve(res);
      q(0) += step(0);
      q(2) += step(1);
      if (it == 49) throw NumericalError("ball_bearing: ring equilibrium did not converge");
    }
  }
  BallEquilibrium e;
  e.displacement = q;
  e.centrifugal_force = centrifugalForce(spin);
  loads(q, spin, &e.stiffness, &e.balls);
  return e;
}

BallBearing::BallBearing(const BallGeometry& g, double fr, double fa, bool fixed, bool tilt)
    : model_(g), fr_(fr), fa_(fa), fixed_(fixed), tilt_(tilt) {
  if (g.contact_angle > 0.0 && fa == 0.0 && !fixed)
    throw InputError("ball_bearing: an angular-contact bearing (contact_angle_deg > 0) needs axial_preload > 0");
  model_.solve(fr_, fa_, 0.0, fixed_);  // validate the operating point now
}

BearingCoefficients BallBearing::coefficients(double spin, double) const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = memo_.find(spin); it != memo_.end()) return it->second;
  }
  const BallEquilibrium e = model_.solve(fr_, fa_, std::fabs(spin), fixed_);
  Mat5 K = e.stiffness;
  if (!fixed_ && fa_ > 0.0 && K(2, 2) > 0.0) {  // constant axial force: condense the axial freedom
    K -= K.col(2) * K.row(2) / K(2, 2);
  }
  BearingCoefficients c;
  c.K << K(0, 0), K(0, 1), K(1, 0), K(1, 1);
  if (tilt_) c.K_angular << K(3, 3), K(3, 4), K(4, 3), K(4, 4);
  std::lock_guard<std::mutex> lock(mutex_);
  if (memo_.size() > 4096) memo_.clear();
  memo_.emplace(spin, c);
  return c;
}

TabulatedBallBearing::TabulatedBallBearing(const std::string& file, tables::Outside outside)
    : table_(std::make_unique<tables::CoefficientTable>(CsvTable::read(file), outside,
                                                        std::vector<std::string>{"k", "b", "k_theta", "b_theta"})) {}

void register_into(Registry& registry) {
  ParamSchema s;
  s.integer("balls", 0, "number of balls Z (>= 3; leave 0 with stiffness_table)", 0, 1000);
  s.real("ball_diameter", std::nullopt, Quantity::Length, "ball diameter D", 1e-4, 1.0);
  s.real("pitch_diameter", std::nullopt, Quantity::Length, "pitch diameter d_m", 1e-3, 10.0);
  s.real("inner_conformity", 0.52, Quantity::Dimensionless, "[-] inner groove radius / ball diameter f_i", 0.5, 1.0);
  s.real("outer_conformity", 0.52, Quantity::Dimensionless, "[-] outer groove radius / ball diameter f_o", 0.5, 1.0);
  s.real("contact_angle_deg", 0.0, Quantity::Dimensionless,
         "[deg] free contact angle of an angular-contact bearing (0: deep groove)", 0.0, 60.0);
  s.real("diametral_clearance", 0.0, Quantity::Length, "diametral clearance P_d of a deep-groove bearing", 0.0, 0.01);
  s.real("axial_preload", 0.0, Quantity::Force, "axial preload F_a on the inner ring", 0.0, 1e8);
  s.real("radial_load", 0.0, Quantity::Force, "static radial load F_r along +x", 0.0, 1e8);
  s.real("elastic_modulus", 2.08e11, Quantity::Modulus, "Young's modulus of balls and rings (default bearing steel)", 1e9, 1e13);
  s.real("poisson", 0.3, Quantity::Dimensionless, "[-] Poisson's ratio of balls and rings", 0.0, 0.5);
  s.real("ball_density", 7850.0, Quantity::Density, "ball material density (centrifugal force; 0: none)", 0.0, 1e5);
  s.text("axial_constraint", "constant_force", {"constant_force", "fixed"},
         "constant_force: spring preload, the axial load stays F_a; fixed: the axial position set at standstill is kept");
  s.boolean("tilt_stiffness", false, "also return the Hertzian tilt (angular) stiffness");
  s.path("stiffness_table", "instead of the geometry: CSV 'speed [rpm], k [N/m]' (optional k_theta, b, b_theta)");
  s.text("outside", "error", {"error", "clamp"}, "stiffness_table outside its speed range: error or clamp");
  registry.add<BearingImpedance>(
      "ball_bearing", "ball bearing: Hertz contact, load distribution, centrifugal ball load (or a stiffness table)",
      std::move(s), [](const ParamSet& p) -> std::unique_ptr<BearingImpedance> {
        if (p.has("stiffness_table")) {
          if (p.integer("balls") != 0 || p.has("ball_diameter") || p.has("pitch_diameter"))
            throw InputError("ball_bearing: give either 'stiffness_table' or the geometry (balls, ball_diameter, "
                             "pitch_diameter, ...), not both");
          return std::make_unique<TabulatedBallBearing>(p.text("stiffness_table"), tables::parseOutside(p.text("outside")));
        }
        for (const char* name : {"ball_diameter", "pitch_diameter"})
          if (!p.has(name))
            throw InputError(std::string("ball_bearing needs the parameter '") + name + "' (a length), or 'stiffness_table'");
        BallGeometry g;
        g.balls = int(p.integer("balls"));
        g.ball_diameter = p.real("ball_diameter");
        g.pitch_diameter = p.real("pitch_diameter");
        g.inner_conformity = p.real("inner_conformity");
        g.outer_conformity = p.real("outer_conformity");
        g.contact_angle = p.real("contact_angle_deg") * kPi / 180.0;
        g.diametral_clearance = p.real("diametral_clearance");
        g.elastic_modulus = p.real("elastic_modulus");
        g.poisson = p.real("poisson");
        g.density = p.real("ball_density");
        return std::make_unique<BallBearing>(g, p.real("radial_load"), p.real("axial_preload"),
                                             p.text("axial_constraint") == "fixed", p.boolean("tilt_stiffness"));
      });
}

}  // namespace whirl::plugins::ball
