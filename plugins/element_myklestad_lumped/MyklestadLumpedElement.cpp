#include "MyklestadLumpedElement.hpp"

#include "whirl/core/Error.hpp"

namespace whirl::plugins::myklestad {

MyklestadLumpedElement::MyklestadLumpedElement(int subdivisions, bool rotary_correction,
                                               bool pitching_inertia)
    : subdivisions_(subdivisions), rotary_correction_(rotary_correction), pitching_(pitching_inertia) {
  if (subdivisions_ < 1)
    throw InputError("element myklestad_lumped: subdivisions = " + std::to_string(subdivisions_) +
                     " must be >= 1");
}

int MyklestadLumpedElement::pieces(const SegmentSection&, double) const { return subdivisions_; }

Matrix4d MyklestadLumpedElement::lateralTransfer(const SegmentSection& s, double l,
                                                 const WhirlPoint& at) const {
  // massless Euler-Bernoulli field on u = (w, theta, M, V) (spec Sec. 5.8)
  const double l2 = l * l;
  Matrix4d F0;
  F0 << 1.0, l, 0.5 * l2 / s.EI, l2 * l / (6.0 * s.EI),
        0.0, 1.0, l / s.EI, 0.5 * l2 / s.EI,
        0.0, 0.0, 1.0, l,
        0.0, 0.0, 0.0, 1.0;
  // half of the piece's mass at each end: V_R = V_L + nu^2 m w, M_R = M_L - nu^2 J theta
  const double nu2 = at.nu * at.nu;
  const double half_mass = 0.5 * s.mu * l;
  const double pitch = pitching_ ? half_mass * 0.25 * l2 / 3.0 : 0.0;
  Matrix4d P = Matrix4d::Identity();
  P(3, 0) = nu2 * half_mass;
  P(2, 1) = -nu2 * pitch;
  return P * F0 * P;
}

Matrix2d MyklestadLumpedElement::torsionalTransfer(const SegmentSection& s, double l, double nu) const {
  // P(J/2) [[1, l/GJ], [0, 1]] P(J/2) with P = [[1, 0], [-nu^2 J/2, 1]], J = rho J_m l,
  // multiplied out: a = nu^2 J l / (2 GJ).
  const double flex = l / s.GJ;
  const double inertia = nu * nu * s.rhoJ * l;  // nu^2 J
  const double a = 0.5 * inertia * flex;
  Matrix2d F;
  F << 1.0 - a, flex, -inertia * (1.0 - 0.5 * a), 1.0 - a;
  return F;
}

EndInertia MyklestadLumpedElement::endInertia(const SegmentSection& s) const {
  EndInertia e;
  if (rotary_correction_) {
    e.transverse = 0.5 * s.rhoI * s.length;
    e.polar = 0.5 * s.rhoJ * s.length;
  }
  return e;
}

void register_into(Registry& registry) {
  ParamSchema schema;
  schema.integer("subdivisions", 10,
                 "equal pieces per segment, each a massless beam (torsion: spring) with half of "
                 "its mass (polar inertia) lumped at either end; a sub-length of the order of the "
                 "diameter is the classical advice",
                 1, 1000000);
  schema.boolean("rotary_correction", true,
                 "lump half of each segment's rotary (transverse) and gyroscopic (polar) "
                 "inertia at both of its ends, as the seed does (spec Sec. 5.3)");
  schema.boolean("pitching_inertia", false,
                 "give each lumped half-piece mass its pitching inertia about the piece end, "
                 "(rho A_m l/2)(l/2)^2/3 (spec Sec. 5.8; off matches the distributed model)");
  registry.add<ElementTransfer>(
      "myklestad_lumped",
      "classical Myklestad-Prohl lumped model: massless beam pieces with half-piece masses at "
      "their ends; lumped Holzer torsion",
      std::move(schema), [](const ParamSet& p) {
        return std::make_unique<MyklestadLumpedElement>(int(p.integer("subdivisions")),
                                                        p.boolean("rotary_correction"),
                                                        p.boolean("pitching_inertia"));
      });
}

}  // namespace whirl::plugins::myklestad
