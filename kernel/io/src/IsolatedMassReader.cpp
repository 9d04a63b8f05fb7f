#include "whirl/io/IsolatedMassReader.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <toml++/toml.h>

#include "whirl/core/Error.hpp"

namespace whirl::isolator {

namespace {

/// Shortest decimal text that reads back as exactly v.
std::string formatNumber(double v) {
  for (int p = 15; p <= 17; ++p) {
    std::ostringstream os;
    os.precision(p);
    os << v;
    if (p == 17 || std::strtod(os.str().c_str(), nullptr) == v) return os.str();
  }
  return "";
}

std::string joinList(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

/// Reads one TOML table of the model file, remembering the keys read so that unknown keys
/// are reported (with the valid ones) instead of being ignored.
class Table {
 public:
  Table(const toml::table& t, std::string file, std::string path)
      : t_(t), file_(std::move(file)), path_(std::move(path)) {}

  std::string where(const toml::node* n = nullptr) const {
    const auto& src = n ? n->source() : t_.source();
    return file_ + ":" + std::to_string(src.begin.line);
  }
  std::string keyName(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    throw InputError(where(t_.get(key)) + ": key '" + keyName(key) + "' " + msg);
  }
  bool has(const std::string& key) const { return t_.contains(key); }
  const toml::node* node(const std::string& key) {
    used_.insert(key);
    const toml::node* n = t_.get(key);
    if (!n) throw InputError(where() + ": missing key '" + keyName(key) + "'");
    return n;
  }

  double number(const std::string& key) {
    const toml::node* n = node(key);
    auto v = n->value<double>();
    if (!v || !(n->is_integer() || n->is_floating_point())) fail(key, "must be a number");
    if (!std::isfinite(*v)) fail(key, "must be finite");
    return *v;
  }
  double number(const std::string& key, double fallback) { return has(key) ? number(key) : (used_.insert(key), fallback); }
  double positive(const std::string& key) {
    const double v = number(key);
    if (!(v > 0.0)) fail(key, "= " + formatNumber(v) + " must be positive");
    return v;
  }
  std::string text(const std::string& key) {
    const toml::node* n = node(key);
    if (auto v = n->value<std::string>()) return *v;
    fail(key, "must be a string");
  }
  std::string text(const std::string& key, const std::string& fallback) {
    return has(key) ? text(key) : (used_.insert(key), fallback);
  }
  /// A list of numbers (a single number counts as a list of one).
  std::vector<double> numbers(const std::string& key) {
    const toml::node* n = node(key);
    std::vector<double> out;
    if (n->is_integer() || n->is_floating_point()) return {number(key)};
    const toml::array* a = n->as_array();
    if (!a) fail(key, "must be a number or an array of numbers");
    for (const auto& e : *a) {
      auto v = e.value<double>();
      if (!v || !(e.is_integer() || e.is_floating_point())) fail(key, "must be an array of numbers");
      if (!std::isfinite(*v)) fail(key, "must contain finite numbers");
      out.push_back(*v);
    }
    return out;
  }
  /// Three components [x, y, z]; a single number means the same value along all three.
  Vector3d triple(const std::string& key, bool allow_scalar) {
    const auto v = numbers(key);
    if (v.size() == 1 && allow_scalar) return Vector3d::Constant(v[0]);
    if (v.size() != 3)
      fail(key, "must be an array of three numbers [x, y, z]" + std::string(allow_scalar ? " or one number" : "") +
                    "; " + std::to_string(v.size()) + " given");
    return Vector3d(v[0], v[1], v[2]);
  }
  Vector3d triple(const std::string& key, bool allow_scalar, const Vector3d& fallback) {
    return has(key) ? triple(key, allow_scalar) : (used_.insert(key), fallback);
  }
  Vector3d nonNegativeTriple(const std::string& key, const Vector3d& fallback) {
    const Vector3d v = triple(key, true, fallback);
    for (int i = 0; i < 3; ++i)
      if (v[i] < 0.0) fail(key, "component " + std::string(1, "xyz"[i]) + " = " + formatNumber(v[i]) + " must be >= 0");
    return v;
  }
  Matrix3d matrix3(const std::string& key) {
    const toml::node* n = node(key);
    const toml::array* rows = n->as_array();
    Matrix3d m;
    if (!rows || rows->size() != 3) fail(key, "must be a 3x3 array of numbers [[..], [..], [..]]");
    for (std::size_t i = 0; i < 3; ++i) {
      const toml::array* r = (*rows)[i].as_array();
      if (!r || r->size() != 3) fail(key, "must be a 3x3 array of numbers [[..], [..], [..]]");
      for (std::size_t j = 0; j < 3; ++j) {
        auto v = (*r)[j].value<double>();
        if (!v || !std::isfinite(*v)) fail(key, "must be a 3x3 array of finite numbers");
        m(Eigen::Index(i), Eigen::Index(j)) = *v;
      }
    }
    return m;
  }
  void finish(const std::vector<std::string>& valid) const {
    for (const auto& [k, v] : t_) {
      const std::string key(k.str());
      if (used_.count(key)) continue;
      throw InputError(where(&v) + ": unknown key '" + keyName(key) + "'; valid: " + joinList(valid));
    }
  }

 private:
  const toml::table& t_;
  std::string file_, path_;
  std::set<std::string> used_;
};

std::string valueText(const toml::node& n, const std::string& where_key) {
  if (auto s = n.value<std::string>(); s && n.is_string()) return *s;
  if (n.is_boolean()) return *n.value<bool>() ? "true" : "false";
  if (n.is_integer()) return std::to_string(*n.value<int64_t>());
  if (n.is_floating_point()) return formatNumber(*n.value<double>());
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
    if (!(z >= 0.0 && z < 1.0)) r.fail(key, "= " + formatNumber(z) + " is invalid; valid: 0 <= ratio < 1");
    return z;
  };
  auto checkQ = [&](const std::string& key, double q) {
    if (!(q > 0.5)) r.fail(key, "= " + formatNumber(q) + " is invalid; valid: Q > 0.5 (ratio = 1/(2Q) < 1)");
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

IsolatedMassFile parse(const toml::table& root, const std::string& file) {
  static const std::vector<std::string> kTop = {"model", "body", "isolator", "four_corner", "damping", "study"};
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    bool ok = false;
    for (const auto& s : kTop) ok = ok || s == key;
    if (!ok)
      throw InputError(file + ":" + std::to_string(v.source().begin.line) + ": unknown table '" + key +
                       "'; valid: " + joinList(kTop));
  }
  IsolatedMassFile out;
  IsolatedMassModel& m = out.model;
  m.source = file;

  const toml::table* head = root["model"].as_table();
  if (!head) throw InputError(file + ": missing table [model] (with kind = \"isolated_mass\" and units)");
  Table model(*head, file, "model");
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
  const Units& u = m.units;
  model.finish({"name", "kind", "units", "gravity"});

  const toml::table* body = root["body"].as_table();
  if (!body) throw InputError(file + ": missing table [body] (mass, inertia, cg)");
  Table b(*body, file, "body");
  const double mass = b.number("mass");
  if (!(mass > 0.0)) b.fail("mass", "= " + formatNumber(mass) + " must be positive");
  m.mass = u.toSI(Quantity::Mass, mass);
  if (b.has("inertia") && b.has("inertia_tensor")) b.fail("inertia_tensor", "conflicts with 'inertia': give one");
  if (b.has("inertia_tensor")) {
    const Matrix3d J = b.matrix3("inertia_tensor");
    if ((J - J.transpose()).cwiseAbs().maxCoeff() > 1e-12 * J.cwiseAbs().maxCoeff())
      b.fail("inertia_tensor", "must be symmetric");
    m.inertia = u.toSI(Quantity::Inertia, 1.0) * J;
  } else if (b.has("inertia")) {
    const Vector3d J = b.triple("inertia", false);
    for (int i = 0; i < 3; ++i)
      if (!(J[i] > 0.0)) b.fail("inertia", "component " + std::string(1, "xyz"[i]) + " = " + formatNumber(J[i]) + " must be positive");
    m.inertia = (u.toSI(Quantity::Inertia, 1.0) * J).asDiagonal();
  } else {
    throw InputError(b.where() + ": missing key 'body.inertia' ([Jxx, Jyy, Jzz] about the CG) or 'body.inertia_tensor'");
  }
  {
    Eigen::SelfAdjointEigenSolver<Matrix3d> es(m.inertia);
    const Vector3d p = es.eigenvalues();
    if (!(p.minCoeff() > 0.0))
      b.fail(b.has("inertia_tensor") ? "inertia_tensor" : "inertia", "is not positive definite (a principal moment is <= 0)");
    if (p[0] + p[1] < p[2] * (1.0 - 1e-9))
      m.warnings.push_back(b.where() + ": the principal moments of inertia violate J1 + J2 >= J3, which every rigid body satisfies; check the inertia values");
  }
  m.cg = u.toSI(Quantity::Length, 1.0) * b.triple("cg", false, Vector3d::Zero());
  b.finish({"mass", "inertia", "inertia_tensor", "cg"});

  const toml::node* isos = root.get("isolator");
  const toml::node* corner = root.get("four_corner");
  if (isos && corner)
    throw InputError(file + ":" + std::to_string(corner->source().begin.line) +
                     ": [four_corner] conflicts with [[isolator]]: give the isolators one way");
  const double kL = u.toSI(Quantity::Length, 1.0), kK = u.toSI(Quantity::Stiffness, 1.0),
               kKr = u.toSI(Quantity::AngularStiffness, 1.0), kC = u.toSI(Quantity::Damping, 1.0),
               kCr = u.toSI(Quantity::AngularDamping, 1.0);
  if (isos) {
    const toml::array* a = isos->as_array();
    if (!a || !a->is_array_of_tables())
      throw InputError(file + ":" + std::to_string(isos->source().begin.line) + ": 'isolator' must be an array of tables ([[isolator]])");
    std::size_t index = 0;
    for (const auto& node : *a) {
      ++index;
      Table r(*node.as_table(), file, "isolator[" + std::to_string(index) + "]");
      Isolator iso;
      iso.origin = r.where();
      iso.name = r.text("name", std::to_string(index));
      iso.position = kL * r.triple("position", false);
      iso.stiffness = kK * r.nonNegativeTriple("stiffness", Vector3d::Zero());
      if (!r.has("stiffness")) r.fail("stiffness", "is missing: give [kx, ky, kz] or one value for all three");
      iso.rotational_stiffness = kKr * r.nonNegativeTriple("rotational_stiffness", Vector3d::Zero());
      iso.damping = kC * r.nonNegativeTriple("damping", Vector3d::Zero());
      iso.rotational_damping = kCr * r.nonNegativeTriple("rotational_damping", Vector3d::Zero());
      r.finish({"name", "position", "stiffness", "rotational_stiffness", "damping", "rotational_damping"});
      m.isolators.push_back(iso);
    }
  } else if (corner) {
    const toml::table* t = corner->as_table();
    if (!t) throw InputError(file + ": 'four_corner' must be a table");
    Table r(*t, file, "four_corner");
    FourCornerLayout L;
    L.a1 = kL * r.number("a1");
    L.a2 = kL * r.number("a2");
    L.b = kL * r.number("b");
    L.c1 = kL * r.number("c1");
    L.c2 = kL * r.number("c2");
    if (!r.has("stiffness")) r.fail("stiffness", "is missing: give [kx, ky, kz] per isolator or one value for all three");
    L.stiffness = kK * r.nonNegativeTriple("stiffness", Vector3d::Zero());
    L.rotational_stiffness = kKr * r.nonNegativeTriple("rotational_stiffness", Vector3d::Zero());
    L.damping = kC * r.nonNegativeTriple("damping", Vector3d::Zero());
    L.rotational_damping = kCr * r.nonNegativeTriple("rotational_damping", Vector3d::Zero());
    r.finish({"a1", "a2", "b", "c1", "c2", "stiffness", "rotational_stiffness", "damping", "rotational_damping"});
    m.isolators = fourCornerIsolators(L);
    for (auto& iso : m.isolators) iso.origin = r.where();
    m.cg = Vector3d::Zero();
    if (body->contains("cg"))
      throw InputError(b.where() + ": key 'body.cg' cannot be combined with [four_corner] (the layout is relative to the CG)");
  } else {
    throw InputError(file + ": the model has no isolators: give [[isolator]] tables or a [four_corner] table");
  }

  if (const toml::node* d = root.get("damping")) {
    const toml::table* t = d->as_table();
    if (!t) throw InputError(file + ": 'damping' must be a table");
    Table r(*t, file, "damping");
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
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(name + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  return parse(root, name);
}

IsolatedMassFile readIsolatedMassFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open model file");
  std::stringstream ss;
  ss << in.rdbuf();
  return readIsolatedMassText(ss.str(), path);
}

}  // namespace whirl::isolator
