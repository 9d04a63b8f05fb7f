#include "whirl/io/ModelReader.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "whirl/core/Error.hpp"

namespace whirl {

namespace {

std::string formatNumber(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

/// Reads one TOML table, tracking which keys were used so that unknown keys are errors.
class TableReader {
 public:
  TableReader(const toml::table& t, std::string file, std::string path)
      : t_(t), file_(std::move(file)), path_(std::move(path)) {}

  std::string where(const toml::node* n = nullptr) const {
    const auto& src = n ? n->source() : t_.source();
    return file_ + ":" + std::to_string(src.begin.line);
  }
  std::string keyName(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    const toml::node* n = t_.get(key);
    throw InputError(where(n) + ": key '" + keyName(key) + "' " + msg);
  }

  bool has(const std::string& key) const { return t_.contains(key); }

  double number(const std::string& key) {
    used_.insert(key);
    const toml::node* n = t_.get(key);
    if (!n) throw InputError(where() + ": missing key '" + keyName(key) + "'");
    if (auto v = n->value<double>()) return *v;
    fail(key, "must be a number");
  }
  double number(const std::string& key, double fallback) {
    return has(key) ? number(key) : (used_.insert(key), fallback);
  }
  double positive(const std::string& key) {
    const double v = number(key);
    if (!(v > 0.0)) fail(key, "= " + formatNumber(v) + " must be positive");
    return v;
  }
  double nonNegative(const std::string& key, double fallback) {
    const double v = number(key, fallback);
    if (!(v >= 0.0)) fail(key, "= " + formatNumber(v) + " must be >= 0");
    return v;
  }
  long integer(const std::string& key) {
    used_.insert(key);
    const toml::node* n = t_.get(key);
    if (!n) throw InputError(where() + ": missing key '" + keyName(key) + "'");
    if (auto v = n->value<int64_t>(); v && n->is_integer()) return long(*v);
    fail(key, "must be an integer");
  }
  long integer(const std::string& key, long fallback) {
    return has(key) ? integer(key) : (used_.insert(key), fallback);
  }
  std::string text(const std::string& key) {
    used_.insert(key);
    const toml::node* n = t_.get(key);
    if (!n) throw InputError(where() + ": missing key '" + keyName(key) + "'");
    if (auto v = n->value<std::string>()) return *v;
    fail(key, "must be a string");
  }
  std::string text(const std::string& key, const std::string& fallback) {
    return has(key) ? text(key) : (used_.insert(key), fallback);
  }
  std::vector<std::string> words(const std::string& key) {
    used_.insert(key);
    std::vector<std::string> out;
    const toml::node* n = t_.get(key);
    if (!n) return out;
    if (auto s = n->value<std::string>()) return {*s};
    const toml::array* a = n->as_array();
    if (!a) fail(key, "must be a string or an array of strings");
    for (const auto& e : *a) {
      auto s = e.value<std::string>();
      if (!s) fail(key, "must be an array of strings");
      out.push_back(*s);
    }
    return out;
  }
  /// Station number (1-based in the file) -> 0-based, range-checked.
  int station(const std::string& key, int stations) {
    const long s = integer(key);
    if (s < 1 || s > stations)
      fail(key, "= " + std::to_string(s) + " is out of range; valid: 1.." + std::to_string(stations));
    return int(s - 1);
  }
  /// Every key not yet read, as raw text parameters (for plugin parameter lists).
  RawParams rest() {
    RawParams out;
    for (const auto& [k, v] : t_) {
      const std::string key(k.str());
      if (used_.count(key)) continue;
      used_.insert(key);
      std::string txt;
      if (auto d = v.value<double>(); d && (v.is_floating_point() || v.is_integer())) {
        txt = v.is_integer() ? std::to_string(*v.value<int64_t>()) : formatNumber(*d);
      } else if (auto b = v.value<bool>()) {
        txt = *b ? "true" : "false";
      } else if (auto s = v.value<std::string>()) {
        txt = *s;
      } else {
        fail(key, "must be a number, boolean or string");
      }
      out[key] = RawParam{txt, where(&v) + ": key '" + keyName(key) + "'",
                          std::filesystem::path(file_).parent_path().string()};
    }
    return out;
  }
  /// Error on any key that was never read.
  void finish(const std::vector<std::string>& valid) const {
    for (const auto& [k, v] : t_) {
      const std::string key(k.str());
      if (used_.count(key)) continue;
      std::string list;
      for (const auto& s : valid) list += (list.empty() ? "" : ", ") + s;
      throw InputError(where(&v) + ": unknown key '" + keyName(key) + "'; valid: " + list);
    }
  }

 private:
  const toml::table& t_;
  std::string file_, path_;
  std::set<std::string> used_;
};

const toml::array* arrayOfTables(const toml::table& root, const std::string& key,
                                 const std::string& file) {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    throw InputError(file + ":" + std::to_string(n->source().begin.line) + ": '" + key +
                     "' must be an array of tables ([[" + key + "]])");
  return a;
}

RotorModel parse(const toml::table& root, const std::string& file) {
  static const std::vector<std::string> kTopKeys = {"model",  "material",   "segment", "disk",
                                                    "bearing", "constraint", "action",
                                                    "torsional_spring", "nominal_spring"};
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    bool ok = false;
    for (const auto& s : kTopKeys) ok = ok || s == key;
    if (!ok) {
      std::string list;
      for (const auto& s : kTopKeys) list += (list.empty() ? "" : ", ") + s;
      throw InputError(file + ":" + std::to_string(v.source().begin.line) + ": unknown table '" +
                       key + "'; valid: " + list);
    }
  }

  RotorModel m;
  m.source = file;
  const toml::table* head = root["model"].as_table();
  if (!head) throw InputError(file + ": missing table [model] (with name and units)");
  TableReader model(*head, file, "model");
  m.name = model.text("name", "unnamed rotor");
  const std::string kind = model.text("kind", "rotor");
  if (kind != "rotor") model.fail("kind", "= '" + kind + "' is not a rotor model");
  const std::string units_name = model.text("units");
  UnitSystem system;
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

  // segments
  const toml::array* segs = arrayOfTables(root, "segment", file);
  if (!segs || segs->empty()) throw InputError(file + ": the model has no [[segment]]");
  std::size_t index = 0;
  for (const auto& node : *segs) {
    ++index;
    TableReader r(*node.as_table(), file, "segment[" + std::to_string(index) + "]");
    Segment s;
    s.length = u.toSI(Quantity::Length, r.positive("length"));
    s.outer_diameter = u.toSI(Quantity::Length, r.positive("outer_diameter"));
    const double id = r.nonNegative("inner_diameter", 0.0);
    s.inner_diameter = u.toSI(Quantity::Length, id);
    if (!(s.inner_diameter < s.outer_diameter))
      r.fail("inner_diameter", "= " + formatNumber(id) + " must be smaller than outer_diameter");
    // mass_outer_diameter = 0 makes a massless segment (a Jeffcott shaft)
    s.mass_outer_diameter = r.has("mass_outer_diameter")
                                ? u.toSI(Quantity::Length, r.nonNegative("mass_outer_diameter", 0.0))
                                : s.outer_diameter;
    const double mid = r.nonNegative(
        "mass_inner_diameter",
        std::min(u.fromSI(Quantity::Length, s.inner_diameter), u.fromSI(Quantity::Length, s.mass_outer_diameter)));
    s.mass_inner_diameter = u.toSI(Quantity::Length, mid);
    if (!(s.mass_inner_diameter <= s.mass_outer_diameter))
      r.fail("mass_inner_diameter", "= " + formatNumber(mid) + " must not exceed mass_outer_diameter");
    const long count = r.integer("count", 1);
    if (count < 1) r.fail("count", "= " + std::to_string(count) + " must be >= 1");
    r.finish({"length", "outer_diameter", "inner_diameter", "mass_outer_diameter",
              "mass_inner_diameter", "count"});
    for (long c = 0; c < count; ++c) m.segments.push_back(s);
  }
  const int stations = m.stationCount();

  // materials
  const toml::array* mats = arrayOfTables(root, "material", file);
  if (!mats || mats->empty()) throw InputError(file + ": the model has no [[material]]");
  index = 0;
  for (const auto& node : *mats) {
    ++index;
    TableReader r(*node.as_table(), file, "material[" + std::to_string(index) + "]");
    Material mat;
    mat.name = r.text("name", "material " + std::to_string(index));
    mat.density = u.toSI(Quantity::Density, r.positive("density"));
    mat.E = u.toSI(Quantity::Modulus, r.positive("elastic_modulus"));
    mat.G = u.toSI(Quantity::Modulus, r.positive("shear_modulus"));
    const long first = r.integer("from_segment", index == 1 ? 1 : 0);
    const long lo = m.materials.empty() ? 1 : m.materials.back().first_segment + 2;
    if (index == 1 && first != 1) r.fail("from_segment", "of the first material must be 1");
    if (first < lo || first > long(m.segments.size()))
      r.fail("from_segment", "= " + std::to_string(first) + " is out of range; valid: " +
                                 std::to_string(lo) + ".." + std::to_string(m.segments.size()));
    mat.first_segment = int(first - 1);
    r.finish({"name", "density", "elastic_modulus", "shear_modulus", "from_segment"});
    m.materials.push_back(mat);
  }

  // rigid bodies
  if (const toml::array* disks = arrayOfTables(root, "disk", file)) {
    index = 0;
    for (const auto& node : *disks) {
      ++index;
      TableReader r(*node.as_table(), file, "disk[" + std::to_string(index) + "]");
      RigidBody b;
      b.name = r.text("name", "disk " + std::to_string(index));
      b.station = r.station("station", stations);
      if (r.has("mass") && r.has("weight")) r.fail("weight", "conflicts with 'mass': give one");
      if (r.has("weight"))
        b.mass = u.toSI(Quantity::Force, r.nonNegative("weight", 0.0)) / u.gravitySI();
      else
        b.mass = u.toSI(Quantity::Mass, r.nonNegative("mass", 0.0));
      b.polar = u.toSI(Quantity::Inertia, r.nonNegative("polar_inertia", 0.0));
      b.transverse = u.toSI(Quantity::Inertia, r.nonNegative("transverse_inertia", 0.0));
      b.cg_offset = u.toSI(Quantity::Length, r.number("cg_offset", 0.0));
      r.finish({"name", "station", "mass", "weight", "polar_inertia", "transverse_inertia", "cg_offset"});
      m.bodies.push_back(b);
    }
  }

  // bearings
  if (const toml::array* brgs = arrayOfTables(root, "bearing", file)) {
    index = 0;
    for (const auto& node : *brgs) {
      ++index;
      TableReader r(*node.as_table(), file, "bearing[" + std::to_string(index) + "]");
      BearingSpec b;
      b.origin = r.where();
      b.name = r.text("name", "B" + std::to_string(index));
      b.station = r.station("station", stations);
      b.model = r.text("model");
      BearingStatic st;
      if (r.has("static_k")) st.k = u.toSI(Quantity::Stiffness, r.nonNegative("static_k", 0.0));
      if (r.has("static_k_theta"))
        st.k_theta = u.toSI(Quantity::AngularStiffness, r.nonNegative("static_k_theta", 0.0));
      st.misalignment_x = u.toSI(Quantity::Length, r.number("misalignment_x", 0.0));
      st.misalignment_y = u.toSI(Quantity::Length, r.number("misalignment_y", 0.0));
      b.statics = st;
      std::optional<PedestalProperties> ped;
      for (const char* key : {"pedestal_mass", "pedestal_k", "pedestal_b", "pedestal_inertia", "pedestal_k_theta",
                              "pedestal_b_theta"})
        if (r.has(key)) ped = PedestalProperties{};
      if (ped) {
        ped->mass = u.toSI(Quantity::Mass, r.nonNegative("pedestal_mass", 0.0));
        ped->k = u.toSI(Quantity::Stiffness, r.positive("pedestal_k"));
        ped->b = u.toSI(Quantity::Damping, r.nonNegative("pedestal_b", 0.0));
        ped->inertia = u.toSI(Quantity::Inertia, r.nonNegative("pedestal_inertia", 0.0));
        ped->k_theta = u.toSI(Quantity::AngularStiffness, r.nonNegative("pedestal_k_theta", 0.0));
        ped->b_theta = u.toSI(Quantity::AngularDamping, r.nonNegative("pedestal_b_theta", 0.0));
      }
      b.pedestal = ped;
      b.params = r.rest();
      m.bearings.push_back(b);
    }
  }

  // Level-I nominal springs
  if (const toml::array* noms = arrayOfTables(root, "nominal_spring", file)) {
    index = 0;
    for (const auto& node : *noms) {
      ++index;
      TableReader r(*node.as_table(), file, "nominal_spring[" + std::to_string(index) + "]");
      NominalSpring k;
      k.station = r.station("station", stations);
      k.k = u.toSI(Quantity::Stiffness, r.nonNegative("k", 0.0));
      k.k_theta = u.toSI(Quantity::AngularStiffness, r.nonNegative("k_theta", 0.0));
      r.finish({"station", "k", "k_theta"});
      m.nominal_springs.push_back(k);
    }
  }

  // constraints
  if (const toml::array* cons = arrayOfTables(root, "constraint", file)) {
    index = 0;
    for (const auto& node : *cons) {
      ++index;
      TableReader r(*node.as_table(), file, "constraint[" + std::to_string(index) + "]");
      Constraint c;
      c.station = r.station("station", stations);
      const auto fixed = r.words("fix");
      if (fixed.empty()) r.fail("fix", "is missing; valid entries: deflection, slope, twist");
      for (const auto& f : fixed) {
        if (f == "deflection") c.deflection = true;
        else if (f == "slope") c.slope = true;
        else if (f == "twist") c.twist = true;
        else r.fail("fix", "entry '" + f + "' is unknown; valid: deflection, slope, twist");
      }
      r.finish({"station", "fix"});
      m.constraints.push_back(c);
    }
  }

  // action stations
  if (const toml::array* acts = arrayOfTables(root, "action", file)) {
    index = 0;
    for (const auto& node : *acts) {
      ++index;
      TableReader r(*node.as_table(), file, "action[" + std::to_string(index) + "]");
      ActionStation a;
      a.station = r.station("station", stations);
      if (r.has("code") && r.has("capability")) r.fail("code", "conflicts with 'capability': give one");
      if (r.has("code")) {
        const long code = r.integer("code");
        if (code < 2 || code > 8)
          r.fail("code", "= " + std::to_string(code) + " is not a capability code; valid: 2..8 "
                         "(2 torque, 3 force, 4 moment, 5 torque+force, 6 torque+moment, "
                         "7 force+moment, 8 all)");
        a.torque = code == 2 || code == 5 || code == 6 || code == 8;
        a.force = code == 3 || code == 5 || code == 7 || code == 8;
        a.moment = code == 4 || code == 6 || code == 7 || code == 8;
      } else {
        const auto caps = r.words("capability");
        if (caps.empty()) r.fail("capability", "is missing; valid entries: torque, force, moment");
        for (const auto& c : caps) {
          if (c == "torque") a.torque = true;
          else if (c == "force") a.force = true;
          else if (c == "moment") a.moment = true;
          else r.fail("capability", "entry '" + c + "' is unknown; valid: torque, force, moment");
        }
      }
      r.finish({"station", "capability", "code"});
      m.actions.push_back(a);
    }
  }

  // torsional springs to ground
  if (const toml::array* springs = arrayOfTables(root, "torsional_spring", file)) {
    index = 0;
    for (const auto& node : *springs) {
      ++index;
      TableReader r(*node.as_table(), file, "torsional_spring[" + std::to_string(index) + "]");
      TorsionalSpring t;
      t.station = r.station("station", stations);
      t.k = u.toSI(Quantity::AngularStiffness, r.positive("k"));
      r.finish({"station", "k"});
      m.torsional_springs.push_back(t);
    }
  }
  m.validate();
  return m;
}

}  // namespace

RotorModel readModelText(const std::string& text, const std::string& name) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(name + ":" + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
  return parse(root, name);
}

std::string modelKind(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open model file");
  std::stringstream ss;
  ss << in.rdbuf();
  toml::table root;
  try {
    root = toml::parse(ss.str(), path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
  return root["model"]["kind"].value_or(std::string("rotor"));
}

RotorModel readModelFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open model file");
  std::stringstream ss;
  ss << in.rdbuf();
  return readModelText(ss.str(), path);
}

}  // namespace whirl
