#include "whirl/io/ModelReader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "ModelKeys.hpp"
#include "TomlTable.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl {

namespace {

using io::TomlTable;

/// The number `key` of a table of kind `table` ("segment"), in SI, checked against its
/// declared range (ModelKeys.cpp); `fallback_si` if absent, InputError if absent without one.
double value(TomlTable& r, const char* table, const std::string& key, const Units& u,
             std::optional<double> fallback_si = std::nullopt) {
  const ParamSpec& spec = io::modelKey(std::string(table) + "." + key);
  return fallback_si ? r.real(key, spec, u, *fallback_si) : r.real(key, spec, u);
}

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

/// Where each value of one key was first given, to refuse a second table with the same one.
class FirstSeen {
 public:
  explicit FirstSeen(std::string what) : what_(std::move(what)) {}
  /// InputError at `key` of `r` if `value` was given before ("= 'left' is already the name of
  /// bearing[1].name at m.toml:30"), else remembers it.
  void check(const TomlTable& r, const std::string& key, const std::string& value, const std::string& shown,
             const std::string& advice) {
    const auto [it, fresh] = seen_.emplace(value, r.keyName(key) + " at " + r.keyWhere(key));
    if (!fresh) r.fail(key, "= " + shown + " is already " + what_ + " of " + it->second + "; " + advice);
  }

 private:
  std::string what_;
  std::map<std::string, std::string> seen_;
};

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
  if (model.has("gravity")) g = value(model, "model", "gravity", base);
  m.units = Units(system, g);
  model.finish({"name", "kind", "units", "gravity"});
}

/// One [[segment]] in SI; its keys are checked, the section it makes in checkSection.
Segment readSegment(TomlTable& r, const Units& u) {
  auto q = [&](const char* key, std::optional<double> fallback_si = std::nullopt) {
    return value(r, "segment", key, u, fallback_si);
  };
  constexpr Quantity L = Quantity::Length;
  Segment s;
  s.length = q("length");
  s.outer_diameter = q("outer_diameter");
  s.inner_diameter = q("inner_diameter", 0.0);
  if (!(s.inner_diameter < s.outer_diameter))
    r.fail("inner_diameter", "= " + r.show(u.fromSI(L, s.inner_diameter)) + " must be smaller than outer_diameter");
  // mass_outer_diameter = 0 makes a massless segment (a Jeffcott shaft)
  s.mass_outer_diameter = q("mass_outer_diameter", s.outer_diameter);
  // the default is the smaller of the stiffness inner and the mass outer diameter, as written
  s.mass_inner_diameter =
      q("mass_inner_diameter", u.toSI(L, std::min(u.fromSI(L, s.inner_diameter), u.fromSI(L, s.mass_outer_diameter))));
  if (!(s.mass_inner_diameter <= s.mass_outer_diameter))
    r.fail("mass_inner_diameter",
           "= " + r.show(u.fromSI(L, s.mass_inner_diameter)) + " must not exceed mass_outer_diameter");
  return s;
}

/// The number of copies of a segment, checked against the count and the rotor's total before
/// anything is allocated.
long segmentCount(TomlTable& r, std::size_t before) {
  const ParamSpec& per = io::modelKey("segment.count");
  const ParamSpec& all = io::modelKey("rotor.segments");
  const long count = r.integer("count", 1);
  if (count < long(per.min) || count > long(per.max))
    r.fail("count", "= " + std::to_string(count) + " is out of range; valid: " + std::to_string(long(per.min)) + ".." +
                        std::to_string(long(per.max)));
  if (double(before) + double(count) > all.max)
    r.fail("count", "= " + std::to_string(count) + " makes " + std::to_string(before + std::size_t(count)) +
                        " segments in all; valid: up to " + std::to_string(long(all.max)) + " segments in a rotor");
  return count;
}

/// The rotor's length `total` [m] after the segments read so far: too long at once, too
/// short at the end.
void checkLength(const TomlTable& r, double total, const Units& u, bool last) {
  const ParamSpec& spec = io::modelKey("rotor.length");
  if (total > spec.max || (last && total < spec.min))
    r.checkRange("length", "the rotor a length of", u.fromSI(Quantity::Length, total), total, spec, u);
}

/// Reads the segments; returns, per segment, where its diameters were given (for checkSections).
std::vector<std::string> readSegments(const toml::table& root, const std::string& file, RotorModel& m) {
  const toml::array* segs = io::arrayOfTables(root, "segment", file);
  if (!segs || segs->empty()) throw InputError(file + ": the model has no [[segment]]");
  std::vector<std::string> origins;
  double total = 0.0;
  eachTable(segs, "segment", file, [&](TomlTable& r, std::size_t index) {
    const Segment s = readSegment(r, m.units);
    const long count = segmentCount(r, m.segments.size());
    r.finish({"length", "outer_diameter", "inner_diameter", "mass_outer_diameter", "mass_inner_diameter", "count"});
    m.segments.insert(m.segments.end(), std::size_t(count), s);
    origins.insert(origins.end(), std::size_t(count), r.where() + ": 'segment[" + std::to_string(index) + "]' ");
    total += double(count) * s.length;
    checkLength(r, total, m.units, index == segs->size());
  });
  return origins;
}

/// Derived section properties of every segment (materials known): EI, GJ > 0, all finite.
void checkSections(const RotorModel& m, const std::vector<std::string>& origins) {
  for (int k = 0; k < int(m.segments.size()); ++k) {
    const SegmentSection s = m.section(k);
    const bool ok = s.EI > 0.0 && s.GJ > 0.0 && std::isfinite(s.EI) && std::isfinite(s.GJ) &&
                    std::isfinite(s.mu) && std::isfinite(s.rhoI) && std::isfinite(s.mu * s.length);
    if (!ok)
      throw InputError(origins[std::size_t(k)] + "(segment " + std::to_string(k + 1) +
                       ") has the stiffness EI = " + exact(s.EI) + " N*m^2, GJ = " + exact(s.GJ) +
                       " N*m^2 and mass " + exact(s.mu * s.length) +
                       " kg; valid: EI and GJ > 0 and all finite (outer and inner diameter too close?)");
  }
}

void readMaterials(const toml::table& root, const std::string& file, RotorModel& m) {
  const toml::array* mats = io::arrayOfTables(root, "material", file);
  if (!mats || mats->empty()) throw InputError(file + ": the model has no [[material]]");
  const Units& u = m.units;
  eachTable(mats, "material", file, [&](TomlTable& r, std::size_t index) {
    Material mat;
    mat.name = r.text("name", "material " + std::to_string(index));
    mat.density = value(r, "material", "density", u);
    mat.E = value(r, "material", "elastic_modulus", u);
    mat.G = value(r, "material", "shear_modulus", u);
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
  FirstSeen at("the station");
  eachTable(io::arrayOfTables(root, "disk", file), "disk", file, [&](TomlTable& r, std::size_t index) {
    RigidBody b;
    b.name = r.text("name", "disk " + std::to_string(index));
    b.station = r.station("station", stations);
    const std::string st = std::to_string(b.station + 1);
    at.check(r, "station", st, st,
             "give one [[disk]] per station (two bodies at one station: one disk with their total mass and "
             "inertias about the common centre of gravity)");
    if (r.has("mass") && r.has("weight")) r.fail("weight", "conflicts with 'mass': give one");
    auto q = [&](const char* key) { return value(r, "disk", key, u, 0.0); };
    if (r.has("weight"))
      b.mass = q("weight") / u.gravitySI();
    else
      b.mass = q("mass");
    b.polar = q("polar_inertia");
    b.transverse = q("transverse_inertia");
    b.cg_offset = q("cg_offset");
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
    auto q = [&](const char* key, std::optional<double> fallback_si = 0.0) {
      return value(r, "bearing", key, u, fallback_si);
    };
    ped->mass = q("pedestal_mass");
    ped->k = q("pedestal_k", std::nullopt);
    ped->b = q("pedestal_b");
    ped->inertia = q("pedestal_inertia");
    ped->k_theta = q("pedestal_k_theta");
    ped->b_theta = q("pedestal_b_theta");
  }
  return ped;
}

/// [[bearing]]: the keys Whirl reads; every other key is a parameter of the bearing plugin.
void readBearings(const toml::table& root, const std::string& file, RotorModel& m) {
  const Units& u = m.units;
  const int stations = m.stationCount();
  FirstSeen names("the name");
  eachTable(io::arrayOfTables(root, "bearing", file), "bearing", file, [&](TomlTable& r, std::size_t index) {
    BearingSpec b;
    b.origin = r.where();
    b.name = r.text("name", "B" + std::to_string(index));
    names.check(r, "name", b.name, "'" + b.name + "'", "every bearing needs a name of its own");
    b.station = r.station("station", stations);
    b.model = r.text("model");
    BearingStatic st;
    if (r.has("static_k")) st.k = value(r, "bearing", "static_k", u);
    if (r.has("static_k_theta")) st.k_theta = value(r, "bearing", "static_k_theta", u);
    st.misalignment_x = value(r, "bearing", "misalignment_x", u, 0.0);
    st.misalignment_y = value(r, "bearing", "misalignment_y", u, 0.0);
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
    k.k = value(r, "nominal_spring", "k", u, 0.0);
    k.k_theta = value(r, "nominal_spring", "k_theta", u, 0.0);
    r.finish({"station", "k", "k_theta"});
    m.nominal_springs.push_back(k);
  });
}

void readConstraints(const toml::table& root, const std::string& file, RotorModel& m) {
  const int stations = m.stationCount();
  FirstSeen at("the station");
  eachTable(io::arrayOfTables(root, "constraint", file), "constraint", file, [&](TomlTable& r, std::size_t) {
    Constraint c;
    c.station = r.station("station", stations);
    const std::string st = std::to_string(c.station + 1);
    at.check(r, "station", st, st, "give one [[constraint]] per station, with all its fixes in 'fix'");
    const auto fixed = r.words("fix");
    if (fixed.empty()) r.fail("fix", "is missing; valid entries: deflection, slope, twist");
    for (const auto& f : fixed) {
      bool* flag = f == "deflection" ? &c.deflection : f == "slope" ? &c.slope : f == "twist" ? &c.twist : nullptr;
      if (!flag) r.fail("fix", "entry '" + f + "' is unknown; valid: deflection, slope, twist");
      if (*flag) r.fail("fix", "entry '" + f + "' is given twice; give each once");
      *flag = true;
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
  FirstSeen at("the station");
  eachTable(io::arrayOfTables(root, "action", file), "action", file, [&](TomlTable& r, std::size_t) {
    ActionStation a;
    a.station = r.station("station", stations);
    const std::string st = std::to_string(a.station + 1);
    at.check(r, "station", st, st, "give one [[action]] per station, with all its capabilities");
    readCapabilities(r, a);
    r.finish({"station", "capability", "code"});
    m.actions.push_back(a);
  });
}

void readTorsionalSprings(const toml::table& root, const std::string& file, RotorModel& m) {
  const Units& u = m.units;
  const int stations = m.stationCount();
  FirstSeen at("the station");
  eachTable(io::arrayOfTables(root, "torsional_spring", file), "torsional_spring", file,
            [&](TomlTable& r, std::size_t) {
              TorsionalSpring t;
              t.station = r.station("station", stations);
              const std::string st = std::to_string(t.station + 1);
              at.check(r, "station", st, st, "give one [[torsional_spring]] per station, with the sum of the stiffnesses");
              t.k = value(r, "torsional_spring", "k", u);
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
  const auto segment_origins = readSegments(root, file, m);
  readMaterials(root, file, m);
  checkSections(m, segment_origins);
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
