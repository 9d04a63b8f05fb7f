#include "whirl/io/ModelReader.hpp"

#include <algorithm>
#include <optional>

#include "TomlTable.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl {

namespace {

using io::TomlTable;

/// Every table of the array `[[key]]`, in the file's order, as "key[i]" (1-based index).
template <class Read>
void eachTable(const toml::array* tables, const std::string& key, const std::string& file, Read&& read) {
  if (!tables) return;
  std::size_t index = 0;
  for (const auto& node : *tables) {
    ++index;
    TomlTable r(*node.as_table(), file, key + "[" + std::to_string(index) + "]", exact);
    read(r, index);
  }
}

/// [model]: name, kind, unit system and gravity.
void readHead(const toml::table& root, const std::string& file, RotorModel& m) {
  const toml::table* head = root["model"].as_table();
  if (!head) throw InputError(file + ": missing table [model] (with name and units)");
  TomlTable model(*head, file, "model", exact);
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
  model.finish({"name", "kind", "units", "gravity"});
}

void readSegments(const toml::table& root, const std::string& file, RotorModel& m) {
  const toml::array* segs = io::arrayOfTables(root, "segment", file);
  if (!segs || segs->empty()) throw InputError(file + ": the model has no [[segment]]");
  const Units& u = m.units;
  eachTable(segs, "segment", file, [&](TomlTable& r, std::size_t) {
    Segment s;
    s.length = u.toSI(Quantity::Length, r.positive("length"));
    s.outer_diameter = u.toSI(Quantity::Length, r.positive("outer_diameter"));
    const double id = r.nonNegative("inner_diameter", 0.0);
    s.inner_diameter = u.toSI(Quantity::Length, id);
    if (!(s.inner_diameter < s.outer_diameter))
      r.fail("inner_diameter", "= " + r.show(id) + " must be smaller than outer_diameter");
    // mass_outer_diameter = 0 makes a massless segment (a Jeffcott shaft)
    s.mass_outer_diameter = r.has("mass_outer_diameter")
                                ? u.toSI(Quantity::Length, r.nonNegative("mass_outer_diameter", 0.0))
                                : s.outer_diameter;
    const double mid = r.nonNegative(
        "mass_inner_diameter",
        std::min(u.fromSI(Quantity::Length, s.inner_diameter), u.fromSI(Quantity::Length, s.mass_outer_diameter)));
    s.mass_inner_diameter = u.toSI(Quantity::Length, mid);
    if (!(s.mass_inner_diameter <= s.mass_outer_diameter))
      r.fail("mass_inner_diameter", "= " + r.show(mid) + " must not exceed mass_outer_diameter");
    const long count = r.integer("count", 1);
    if (count < 1) r.fail("count", "= " + std::to_string(count) + " must be >= 1");
    r.finish({"length", "outer_diameter", "inner_diameter", "mass_outer_diameter", "mass_inner_diameter", "count"});
    for (long c = 0; c < count; ++c) m.segments.push_back(s);
  });
}

void readMaterials(const toml::table& root, const std::string& file, RotorModel& m) {
  const toml::array* mats = io::arrayOfTables(root, "material", file);
  if (!mats || mats->empty()) throw InputError(file + ": the model has no [[material]]");
  const Units& u = m.units;
  eachTable(mats, "material", file, [&](TomlTable& r, std::size_t index) {
    Material mat;
    mat.name = r.text("name", "material " + std::to_string(index));
    mat.density = u.toSI(Quantity::Density, r.positive("density"));
    mat.E = u.toSI(Quantity::Modulus, r.positive("elastic_modulus"));
    mat.G = u.toSI(Quantity::Modulus, r.positive("shear_modulus"));
    const long first = r.integer("from_segment", index == 1 ? 1 : 0);
    const long lo = m.materials.empty() ? 1 : m.materials.back().first_segment + 2;
    if (index == 1 && first != 1) r.fail("from_segment", "of the first material must be 1");
    if (first < lo || first > long(m.segments.size()))
      r.fail("from_segment", "= " + std::to_string(first) + " is out of range; valid: " + std::to_string(lo) + ".." +
                                 std::to_string(m.segments.size()));
    mat.first_segment = int(first - 1);
    r.finish({"name", "density", "elastic_modulus", "shear_modulus", "from_segment"});
    m.materials.push_back(mat);
  });
}

void readDisks(const toml::table& root, const std::string& file, RotorModel& m) {
  const Units& u = m.units;
  const int stations = m.stationCount();
  eachTable(io::arrayOfTables(root, "disk", file), "disk", file, [&](TomlTable& r, std::size_t index) {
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
  });
}

/// The pedestal under a bearing, if any pedestal_* key is given.
std::optional<PedestalProperties> readPedestal(TomlTable& r, const Units& u) {
  std::optional<PedestalProperties> ped;
  for (const char* key :
       {"pedestal_mass", "pedestal_k", "pedestal_b", "pedestal_inertia", "pedestal_k_theta", "pedestal_b_theta"})
    if (r.has(key)) ped = PedestalProperties{};
  if (ped) {
    ped->mass = u.toSI(Quantity::Mass, r.nonNegative("pedestal_mass", 0.0));
    ped->k = u.toSI(Quantity::Stiffness, r.positive("pedestal_k"));
    ped->b = u.toSI(Quantity::Damping, r.nonNegative("pedestal_b", 0.0));
    ped->inertia = u.toSI(Quantity::Inertia, r.nonNegative("pedestal_inertia", 0.0));
    ped->k_theta = u.toSI(Quantity::AngularStiffness, r.nonNegative("pedestal_k_theta", 0.0));
    ped->b_theta = u.toSI(Quantity::AngularDamping, r.nonNegative("pedestal_b_theta", 0.0));
  }
  return ped;
}

/// [[bearing]]: the keys Whirl reads; every other key is a parameter of the bearing plugin.
void readBearings(const toml::table& root, const std::string& file, RotorModel& m) {
  const Units& u = m.units;
  const int stations = m.stationCount();
  eachTable(io::arrayOfTables(root, "bearing", file), "bearing", file, [&](TomlTable& r, std::size_t index) {
    BearingSpec b;
    b.origin = r.where();
    b.name = r.text("name", "B" + std::to_string(index));
    b.station = r.station("station", stations);
    b.model = r.text("model");
    BearingStatic st;
    if (r.has("static_k")) st.k = u.toSI(Quantity::Stiffness, r.nonNegative("static_k", 0.0));
    if (r.has("static_k_theta")) st.k_theta = u.toSI(Quantity::AngularStiffness, r.nonNegative("static_k_theta", 0.0));
    st.misalignment_x = u.toSI(Quantity::Length, r.number("misalignment_x", 0.0));
    st.misalignment_y = u.toSI(Quantity::Length, r.number("misalignment_y", 0.0));
    b.statics = st;
    b.pedestal = readPedestal(r, u);
    b.params = r.rest();
    m.bearings.push_back(b);
  });
}

void readNominalSprings(const toml::table& root, const std::string& file, RotorModel& m) {
  const Units& u = m.units;
  const int stations = m.stationCount();
  eachTable(io::arrayOfTables(root, "nominal_spring", file), "nominal_spring", file, [&](TomlTable& r, std::size_t) {
    NominalSpring k;
    k.station = r.station("station", stations);
    k.k = u.toSI(Quantity::Stiffness, r.nonNegative("k", 0.0));
    k.k_theta = u.toSI(Quantity::AngularStiffness, r.nonNegative("k_theta", 0.0));
    r.finish({"station", "k", "k_theta"});
    m.nominal_springs.push_back(k);
  });
}

void readConstraints(const toml::table& root, const std::string& file, RotorModel& m) {
  const int stations = m.stationCount();
  eachTable(io::arrayOfTables(root, "constraint", file), "constraint", file, [&](TomlTable& r, std::size_t) {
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
  });
}

/// An action station's capabilities: `code` (the seed's 2..8) or `capability` words.
void readCapabilities(TomlTable& r, ActionStation& a) {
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
    return;
  }
  const auto caps = r.words("capability");
  if (caps.empty()) r.fail("capability", "is missing; valid entries: torque, force, moment");
  for (const auto& c : caps) {
    if (c == "torque") a.torque = true;
    else if (c == "force") a.force = true;
    else if (c == "moment") a.moment = true;
    else r.fail("capability", "entry '" + c + "' is unknown; valid: torque, force, moment");
  }
}

void readActions(const toml::table& root, const std::string& file, RotorModel& m) {
  const int stations = m.stationCount();
  eachTable(io::arrayOfTables(root, "action", file), "action", file, [&](TomlTable& r, std::size_t) {
    ActionStation a;
    a.station = r.station("station", stations);
    readCapabilities(r, a);
    r.finish({"station", "capability", "code"});
    m.actions.push_back(a);
  });
}

void readTorsionalSprings(const toml::table& root, const std::string& file, RotorModel& m) {
  const Units& u = m.units;
  const int stations = m.stationCount();
  eachTable(io::arrayOfTables(root, "torsional_spring", file), "torsional_spring", file,
            [&](TomlTable& r, std::size_t) {
              TorsionalSpring t;
              t.station = r.station("station", stations);
              t.k = u.toSI(Quantity::AngularStiffness, r.positive("k"));
              r.finish({"station", "k"});
              m.torsional_springs.push_back(t);
            });
}

RotorModel parse(const toml::table& root, const std::string& file) {
  io::checkTopLevel(root, file,
                    {"model", "material", "segment", "disk", "bearing", "constraint", "action", "torsional_spring",
                     "nominal_spring"});
  RotorModel m;
  m.source = file;
  readHead(root, file, m);
  readSegments(root, file, m);
  readMaterials(root, file, m);
  readDisks(root, file, m);
  readBearings(root, file, m);
  readNominalSprings(root, file, m);
  readConstraints(root, file, m);
  readActions(root, file, m);
  readTorsionalSprings(root, file, m);
  m.validate();
  return m;
}

}  // namespace

RotorModel readModelText(const std::string& text, const std::string& name) {
  return parse(io::parseToml(text, name), name);
}

std::string modelKind(const std::string& path) {
  const toml::table root = io::readTomlFile(path);
  return root["model"]["kind"].value_or(std::string("rotor"));
}

RotorModel readModelFile(const std::string& path) { return parse(io::readTomlFile(path), path); }

}  // namespace whirl
