#include "whirl/io/IsolatedMassReader.hpp"

#include <cstdlib>
#include <filesystem>

#include <Eigen/Eigenvalues>

#include "TomlTable.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl::isolator {

namespace {

using Table = io::TomlTable;

std::string valueText(const toml::node& n, const std::string& where_key) {
  if (auto s = n.value<std::string>(); s && n.is_string()) return *s;
  if (n.is_boolean()) return *n.value<bool>() ? "true" : "false";
  if (n.is_integer()) return std::to_string(*n.value<int64_t>());
  if (n.is_floating_point()) return roundTrip(*n.value<double>());
  if (const toml::array* a = n.as_array()) {
    std::string out;
    for (const auto& e : *a) out += (out.empty() ? "" : ", ") + valueText(e, where_key);
    return out;
  }
  throw InputError(where_key + " must be a string, number, boolean or array of them");
}

void readStudy(const toml::table& study, const std::string& file, IsolatedMassFile& out) {
  const std::string dir = std::filesystem::path(file).parent_path().string();
  for (const auto& [sk, sv] : study) {
    const std::string section(sk.str());
    const toml::table* t = sv.as_table();
    if (!t)
      throw InputError(file + ":" + std::to_string(sv.source().begin.line) + ": 'study." + section +
                       "' must be a table ([study." + section + "]) of analysis settings");
    for (const auto& [k, v] : *t) {
      const std::string key(k.str());
      const std::string origin = file + ":" + std::to_string(v.source().begin.line) + ": key 'study." + section + "." + key + "'";
      if (v.is_table()) throw InputError(origin + " must be a value, not a table");
      out.study.push_back(StudyEntry{section + "." + key, valueText(v, origin), origin, dir});
    }
  }
}

ModalDampingSpec readDamping(Table& r) {
  ModalDampingSpec d;
  d.origin = r.where();
  int given = 0;
  for (const char* k : {"ratio", "ratios", "q", "qs"}) given += r.has(k) ? 1 : 0;
  if (given > 1) r.fail(r.has("ratio") ? "ratio" : "ratios", "conflicts with another damping key: give one of ratio, ratios, q, qs");
  auto checkRatio = [&](const std::string& key, double z) {
    if (!(z >= 0.0 && z < 1.0)) r.fail(key, "= " + roundTrip(z) + " is invalid; valid: 0 <= ratio < 1");
    return z;
  };
  auto checkQ = [&](const std::string& key, double q) {
    if (!(q > 0.5)) r.fail(key, "= " + roundTrip(q) + " is invalid; valid: Q > 0.5 (ratio = 1/(2Q) < 1)");
    return 0.5 / q;
  };
  if (r.has("ratio")) d.ratios = {checkRatio("ratio", r.number("ratio"))};
  if (r.has("q")) d.ratios = {checkQ("q", r.number("q"))};
  for (const char* key : {"ratios", "qs"}) {
    if (!r.has(key)) continue;
    const auto v = r.numbers(key);
    if (v.size() != 6) r.fail(key, "must list six values, one per mode in ascending frequency; " + std::to_string(v.size()) + " given");
    for (double x : v) d.ratios.push_back(std::string(key) == "qs" ? checkQ(key, x) : checkRatio(key, x));
  }
  r.finish({"ratio", "ratios", "q", "qs"});
  return d;
}

/// A table of the file read with this reader's number text.
Table table(const toml::table& t, const std::string& file, const std::string& path) {
  return Table(t, file, path, roundTrip);
}

/// [model]: name, kind, unit system and gravity.
void readHead(const toml::table& root, const std::string& file, IsolatedMassModel& m) {
  const toml::table* head = root["model"].as_table();
  if (!head) throw InputError(file + ": missing table [model] (with kind = \"isolated_mass\" and units)");
  Table model = table(*head, file, "model");
  m.name = model.text("name", "isolated mass");
  const std::string kind = model.text("kind", "rotor");
  if (kind != "isolated_mass") model.fail("kind", "= '" + kind + "' is not an isolated-mass model; valid: isolated_mass");
  const std::string units_name = model.text("units");
  UnitSystem system = UnitSystem::SI;
  try {
    system = Units::parse(units_name);
  } catch (const InputError&) {
    model.fail("units", "= '" + units_name + "' is not a unit system; valid: us, si");
  }
  const Units base(system);
  double g = kStandardGravitySI;
  if (model.has("gravity")) g = base.toSI(Quantity::Acceleration, model.positive("gravity"));
  m.units = Units(system, g);
  model.finish({"name", "kind", "units", "gravity"});
}

/// [body] inertia: a full tensor or the principal moments about the CG axes.
void readInertia(Table& b, const Units& u, IsolatedMassModel& m) {
  if (b.has("inertia") && b.has("inertia_tensor")) b.fail("inertia_tensor", "conflicts with 'inertia': give one");
  if (b.has("inertia_tensor")) {
    const Matrix3d J = b.matrix3("inertia_tensor");
    if ((J - J.transpose()).cwiseAbs().maxCoeff() > 1e-12 * J.cwiseAbs().maxCoeff())
      b.fail("inertia_tensor", "must be symmetric");
    m.inertia = u.toSI(Quantity::Inertia, 1.0) * J;
  } else if (b.has("inertia")) {
    const Vector3d J = b.triple("inertia", false);
    for (int i = 0; i < 3; ++i)
      if (!(J[i] > 0.0)) b.fail("inertia", "component " + std::string(1, "xyz"[i]) + " = " + roundTrip(J[i]) + " must be positive");
    m.inertia = (u.toSI(Quantity::Inertia, 1.0) * J).asDiagonal();
  } else {
    throw InputError(b.where() + ": missing key 'body.inertia' ([Jxx, Jyy, Jzz] about the CG) or 'body.inertia_tensor'");
  }
  Eigen::SelfAdjointEigenSolver<Matrix3d> es(m.inertia);
  const Vector3d p = es.eigenvalues();
  if (!(p.minCoeff() > 0.0))
    b.fail(b.has("inertia_tensor") ? "inertia_tensor" : "inertia", "is not positive definite (a principal moment is <= 0)");
  if (p[0] + p[1] < p[2] * (1.0 - 1e-9))
    m.warnings.push_back(b.where() + ": the principal moments of inertia violate J1 + J2 >= J3, which every rigid body satisfies; check the inertia values");
}

/// [body]: mass, inertia and CG.
void readBody(const toml::table& body, const std::string& file, IsolatedMassModel& m) {
  const Units& u = m.units;
  Table b = table(body, file, "body");
  const double mass = b.number("mass");
  if (!(mass > 0.0)) b.fail("mass", "= " + roundTrip(mass) + " must be positive");
  m.mass = u.toSI(Quantity::Mass, mass);
  readInertia(b, u, m);
  m.cg = u.toSI(Quantity::Length, 1.0) * b.triple("cg", false, Vector3d::Zero());
  b.finish({"mass", "inertia", "inertia_tensor", "cg"});
}

/// Multipliers from the model's units to SI of the isolator properties.
struct IsolatorUnits {
  explicit IsolatorUnits(const Units& u)
      : L(u.toSI(Quantity::Length, 1.0)), K(u.toSI(Quantity::Stiffness, 1.0)),
        Kr(u.toSI(Quantity::AngularStiffness, 1.0)), C(u.toSI(Quantity::Damping, 1.0)),
        Cr(u.toSI(Quantity::AngularDamping, 1.0)) {}
  double L, K, Kr, C, Cr;
};

void readIsolators(const toml::array& isos, const std::string& file, IsolatedMassModel& m) {
  const IsolatorUnits k(m.units);
  std::size_t index = 0;
  for (const auto& node : isos) {
    ++index;
    Table r = table(*node.as_table(), file, "isolator[" + std::to_string(index) + "]");
    Isolator iso;
    iso.origin = r.where();
    iso.name = r.text("name", std::to_string(index));
    iso.position = k.L * r.triple("position", false);
    iso.stiffness = k.K * r.nonNegativeTriple("stiffness", Vector3d::Zero());
    if (!r.has("stiffness")) r.fail("stiffness", "is missing: give [kx, ky, kz] or one value for all three");
    iso.rotational_stiffness = k.Kr * r.nonNegativeTriple("rotational_stiffness", Vector3d::Zero());
    iso.damping = k.C * r.nonNegativeTriple("damping", Vector3d::Zero());
    iso.rotational_damping = k.Cr * r.nonNegativeTriple("rotational_damping", Vector3d::Zero());
    r.finish({"name", "position", "stiffness", "rotational_stiffness", "damping", "rotational_damping"});
    m.isolators.push_back(iso);
  }
}

/// [four_corner]: four identical isolators in the layout of fourCornerIsolators().
void readFourCorner(const toml::node& corner, const toml::table& body, const std::string& file,
                    IsolatedMassModel& m) {
  const toml::table* t = corner.as_table();
  if (!t) throw InputError(file + ": 'four_corner' must be a table");
  const IsolatorUnits k(m.units);
  Table r = table(*t, file, "four_corner");
  FourCornerLayout L;
  L.a1 = k.L * r.number("a1");
  L.a2 = k.L * r.number("a2");
  L.b = k.L * r.number("b");
  L.c1 = k.L * r.number("c1");
  L.c2 = k.L * r.number("c2");
  if (!r.has("stiffness")) r.fail("stiffness", "is missing: give [kx, ky, kz] per isolator or one value for all three");
  L.stiffness = k.K * r.nonNegativeTriple("stiffness", Vector3d::Zero());
  L.rotational_stiffness = k.Kr * r.nonNegativeTriple("rotational_stiffness", Vector3d::Zero());
  L.damping = k.C * r.nonNegativeTriple("damping", Vector3d::Zero());
  L.rotational_damping = k.Cr * r.nonNegativeTriple("rotational_damping", Vector3d::Zero());
  r.finish({"a1", "a2", "b", "c1", "c2", "stiffness", "rotational_stiffness", "damping", "rotational_damping"});
  m.isolators = fourCornerIsolators(L);
  for (auto& iso : m.isolators) iso.origin = r.where();
  m.cg = Vector3d::Zero();
  if (body.contains("cg"))
    throw InputError(file + ":" + std::to_string(body.source().begin.line) +
                     ": key 'body.cg' cannot be combined with [four_corner] (the layout is relative to the CG)");
}

IsolatedMassFile parse(const toml::table& root, const std::string& file) {
  io::checkTopLevel(root, file, {"model", "body", "isolator", "four_corner", "damping", "study"});
  IsolatedMassFile out;
  IsolatedMassModel& m = out.model;
  m.source = file;
  readHead(root, file, m);

  const toml::table* body = root["body"].as_table();
  if (!body) throw InputError(file + ": missing table [body] (mass, inertia, cg)");
  readBody(*body, file, m);

  const toml::node* isos = root.get("isolator");
  const toml::node* corner = root.get("four_corner");
  if (isos && corner)
    throw InputError(file + ":" + std::to_string(corner->source().begin.line) +
                     ": [four_corner] conflicts with [[isolator]]: give the isolators one way");
  if (isos)
    readIsolators(*io::arrayOfTables(root, "isolator", file), file, m);
  else if (corner)
    readFourCorner(*corner, *body, file, m);
  else
    throw InputError(file + ": the model has no isolators: give [[isolator]] tables or a [four_corner] table");

  if (const toml::node* d = root.get("damping")) {
    const toml::table* t = d->as_table();
    if (!t) throw InputError(file + ": 'damping' must be a table");
    Table r = table(*t, file, "damping");
    m.modal_damping = readDamping(r);
  }
  if (const toml::node* s = root.get("study")) {
    const toml::table* t = s->as_table();
    if (!t) throw InputError(file + ": 'study' must be a table of [study.<section>] tables");
    readStudy(*t, file, out);
  }
  m.validate();
  return out;
}

}  // namespace

IsolatedMassFile readIsolatedMassText(const std::string& text, const std::string& name) {
  return parse(io::parseToml(text, name), name);
}

IsolatedMassFile readIsolatedMassFile(const std::string& path) { return parse(io::readTomlFile(path), path); }

}  // namespace whirl::isolator
