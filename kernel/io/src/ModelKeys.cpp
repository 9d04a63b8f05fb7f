#include "ModelKeys.hpp"

#include "whirl/core/Error.hpp"

namespace whirl::io {

namespace {

using Q = Quantity;

void declareHeadAndSegments(ParamSchema& s) {
  s.real("model.gravity", std::nullopt, Q::Acceleration, "acceleration of gravity", 1e-3, 1e4);
  s.real("segment.length", std::nullopt, Q::Length, "segment length", 1e-6, 1e3);
  s.real("segment.outer_diameter", std::nullopt, Q::Length, "stiffness outer diameter", 1e-6, 1e2);
  s.real("segment.inner_diameter", 0.0, Q::Length, "stiffness inner diameter (< outer)", 0.0, 1e2);
  s.real("segment.mass_outer_diameter", std::nullopt, Q::Length, "mass outer diameter (0: massless)", 0.0, 1e2);
  s.real("segment.mass_inner_diameter", std::nullopt, Q::Length, "mass inner diameter (<= mass outer)", 0.0, 1e2);
  s.integer("segment.count", 1, "copies of the segment", 1, 100000);
  s.integer("rotor.segments", 1, "segments of the rotor in all (counts included)", 1, 100000);
  s.real("rotor.length", std::nullopt, Q::Length, "length of the rotor (sum of the segments)", 1e-4, 1e4);
  s.real("material.density", std::nullopt, Q::Density, "mass density", 1e-3, 1e5);
  s.real("material.elastic_modulus", std::nullopt, Q::Modulus, "Young's modulus", 1e3, 1e13);
  s.real("material.shear_modulus", std::nullopt, Q::Modulus, "shear modulus", 1e3, 1e13);
}

void declareBodiesAndSupports(ParamSchema& s) {
  s.real("disk.mass", 0.0, Q::Mass, "mass", 0.0, 1e7);
  s.real("disk.weight", 0.0, Q::Force, "weight (mass x gravity)", 0.0, 1e8);
  s.real("disk.polar_inertia", 0.0, Q::Inertia, "polar moment of inertia", 0.0, 1e8);
  s.real("disk.transverse_inertia", 0.0, Q::Inertia, "transverse moment of inertia", 0.0, 1e8);
  s.real("disk.cg_offset", 0.0, Q::Length, "axial offset of the centre of gravity", -1e2, 1e2);
  s.real("bearing.static_k", std::nullopt, Q::Stiffness, "static lineal stiffness", 0.0, 1e20);
  s.real("bearing.static_k_theta", std::nullopt, Q::AngularStiffness, "static angular stiffness", 0.0, 1e20);
  s.real("bearing.misalignment_x", 0.0, Q::Length, "bearing offset along x", -1.0, 1.0);
  s.real("bearing.misalignment_y", 0.0, Q::Length, "bearing offset along y", -1.0, 1.0);
  s.real("bearing.pedestal_mass", 0.0, Q::Mass, "pedestal mass", 0.0, 1e7);
  s.real("bearing.pedestal_k", std::nullopt, Q::Stiffness, "pedestal stiffness", 1e-6, 1e20);
  s.real("bearing.pedestal_b", 0.0, Q::Damping, "pedestal damping", 0.0, 1e15);
  s.real("bearing.pedestal_inertia", 0.0, Q::Inertia, "pedestal inertia", 0.0, 1e8);
  s.real("bearing.pedestal_k_theta", 0.0, Q::AngularStiffness, "pedestal angular stiffness", 0.0, 1e20);
  s.real("bearing.pedestal_b_theta", 0.0, Q::AngularDamping, "pedestal angular damping", 0.0, 1e15);
  s.real("nominal_spring.k", 0.0, Q::Stiffness, "lineal stiffness", 0.0, 1e20);
  s.real("nominal_spring.k_theta", 0.0, Q::AngularStiffness, "angular stiffness", 0.0, 1e20);
  s.real("torsional_spring.k", std::nullopt, Q::AngularStiffness, "torsional stiffness", 1e-6, 1e20);
}

ParamSchema build() {
  ParamSchema s;
  declareHeadAndSegments(s);
  declareBodiesAndSupports(s);
  return s;
}

}  // namespace

const ParamSchema& modelKeys() {
  static const ParamSchema keys = build();
  return keys;
}

const ParamSpec& modelKey(const std::string& name) {
  const ParamSpec* spec = modelKeys().find(name);
  if (!spec) throw Error("model reader: no range declared for '" + name + "'");
  return *spec;
}

}  // namespace whirl::io
