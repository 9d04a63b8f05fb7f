#include "EulerDistributedElement.hpp"

#include <cmath>

namespace whirl::plugins::euler {

namespace {

/// Krylov functions in normalised form for argument x, q = x^4:
/// c0 = (cosh x + cos x)/2, s1 = (sinh x + sin x)/(2x), s2 = (cosh x - cos x)/(2x^2),
/// s3 = (sinh x - sin x)/(2x^3). Each is the entire series sum_n q^n/(4n+k)!, summed
/// directly for x <= 2.5 (no cancellation), closed form beyond.
struct Krylov {
  double c0, s1, s2, s3;
};

/// Reciprocal factorials 1/(4n+k)!, n = 0..kKrylovTerms-1, k = 0..3, for the series.
constexpr int kKrylovTerms = 9;  // q <= 39.0625: the first omitted term q^9/36! < 1e-27 of s3 >= 1/6
struct KrylovCoefficients {
  double c[4][kKrylovTerms];
  constexpr KrylovCoefficients() : c{} {
    double f = 1.0;  // 1/m!
    for (int m = 0; m < 4 * kKrylovTerms; ++m) {
      if (m > 0) f /= m;
      c[m % 4][m / 4] = f;
    }
  }
};
constexpr KrylovCoefficients kKrylov{};

Krylov krylov(double q) {
  if (q <= 39.0625) {  // x <= 2.5: positive terms, Horner in q (independent chains, no division)
    Krylov k{0, 0, 0, 0};
    for (int n = kKrylovTerms - 1; n >= 0; --n) {
      k.c0 = k.c0 * q + kKrylov.c[0][n];
      k.s1 = k.s1 * q + kKrylov.c[1][n];
      k.s2 = k.s2 * q + kKrylov.c[2][n];
      k.s3 = k.s3 * q + kKrylov.c[3][n];
    }
    return k;
  }
  const double x = std::sqrt(std::sqrt(q));
  const double ch = std::cosh(x), sh = std::sinh(x), c = std::cos(x), s = std::sin(x);
  return Krylov{0.5 * (ch + c), 0.5 * (sh + s) / x, 0.5 * (ch - c) / (x * x),
                0.5 * (sh - s) / (x * x * x)};
}

/// cos a and sin(a)/a for p = a^2, series for a <= 2.
void trig(double p, double& c, double& s) {
  if (p <= 4.0) {
    c = 0.0;
    s = 0.0;
    double term = 1.0;  // (-p)^n / (2n)!
    for (int n = 0; n < 30; ++n) {
      c += term;
      const double t1 = term / (2 * n + 1);
      s += t1;
      term = -t1 * p / (2 * n + 2);
      if (std::fabs(term) < 1e-18) break;
    }
    return;
  }
  const double a = std::sqrt(p);
  c = std::cos(a);
  s = std::sin(a) / a;
}

}  // namespace

EulerDistributedElement::EulerDistributedElement(bool rotary_correction, double max_piece_phase)
    : rotary_correction_(rotary_correction), max_phase_(max_piece_phase) {}

int EulerDistributedElement::pieces(const SegmentSection& s, double nu_max) const {
  // lateral phase xi*L and torsional phase k*L at nu_max
  const double lateral = s.EI > 0.0 ? std::sqrt(std::sqrt(nu_max * nu_max * s.mu / s.EI)) * s.length : 0.0;
  const double torsional = s.GJ > 0.0 ? nu_max * std::sqrt(s.rhoJ / s.GJ) * s.length : 0.0;
  const double phase = std::max(lateral, torsional);
  return boundedPieces(phase / max_phase_);
}

Matrix4d EulerDistributedElement::lateralTransfer(const SegmentSection& s, double l,
                                                  const WhirlPoint& at) const {
  const double m2 = at.nu * at.nu * s.mu;  // nu^2 mu
  const double flex = 1.0 / s.EI;
  const double lambda = m2 * flex;        // xi^4
  const double l2 = l * l, l3 = l2 * l;
  const Krylov k = krylov(lambda * l2 * l2);
  Matrix4d F;
  F << k.c0, l * k.s1, l2 * k.s2 * flex, l3 * k.s3 * flex,
       lambda * l3 * k.s3, k.c0, l * k.s1 * flex, l2 * k.s2 * flex,
       m2 * l2 * k.s2, m2 * l3 * k.s3, k.c0, l * k.s1,
       m2 * l * k.s1, m2 * l2 * k.s2, lambda * l3 * k.s3, k.c0;
  return F;
}

Matrix2d EulerDistributedElement::torsionalTransfer(const SegmentSection& s, double l, double nu) const {
  const double m2 = nu * nu * s.rhoJ;  // nu^2 rho J_m
  double c = 1.0, sa = 1.0;
  trig(m2 * l * l / s.GJ, c, sa);
  Matrix2d F;
  F << c, l * sa / s.GJ, -m2 * l * sa, c;
  return F;
}

EndInertia EulerDistributedElement::endInertia(const SegmentSection& s) const {
  EndInertia e;
  if (rotary_correction_) {
    e.transverse = 0.5 * s.rhoI * s.length;
    e.polar = 0.5 * s.rhoJ * s.length;
  }
  return e;
}

void register_into(Registry& registry) {
  ParamSchema schema;
  schema.boolean("rotary_correction", true,
                 "lump half of each segment's rotary (transverse) and gyroscopic (polar) "
                 "inertia at both of its ends, as the seed does (spec Sec. 5.3)");
  schema.real("max_piece_phase", 2.0, Quantity::Dimensionless,
              "largest wave-number x length of one evaluation piece; segments are split "
              "internally for conditioning only (the solution stays exact)",
              0.1, 4.0);
  registry.add<ElementTransfer>(
      "euler_distributed",
      "exact uniform Euler-Bernoulli beam with distributed mass; exact uniform torsion",
      std::move(schema), [](const ParamSet& p) {
        return std::make_unique<EulerDistributedElement>(p.boolean("rotary_correction"),
                                                         p.real("max_piece_phase"));
      });
}

}  // namespace whirl::plugins::euler
