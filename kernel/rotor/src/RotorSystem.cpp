#include "whirl/rotor/RotorSystem.hpp"

#include <algorithm>
#include <sstream>

#include "whirl/bearing/StaticLoadParameter.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/core/ParamText.hpp"

namespace whirl {

namespace {

using Typed = std::map<std::string, ParamSet::Value>;

/// "linear b=1500 N*s/m k=2e+06 N/m  (file)": parameters given in `written`, printed in `shown`.
std::string describe(const PluginInfo& info, const RawParams& raw, const Units& written, const Units& shown,
                     const Typed& typed = {}) {
  return info.key + describeParams(info.schema, raw, written, shown, typed) + "  (" + info.source + ")";
}

/// The raw parameters without those the system fills itself (a static load "auto" or omitted).
RawParams withoutFilled(RawParams raw, const Typed& typed) {
  for (const auto& [name, value] : typed) raw.erase(name);
  return raw;
}

/// "model=linear k=1e5, b=20" -> {model: linear, k: 1e5, b: 20}
std::map<std::string, std::string> parseAssignments(const std::string& text, const std::string& key) {
  std::map<std::string, std::string> out;
  std::string token;
  std::istringstream in(text);
  while (in >> token) {
    std::string item;
    std::istringstream parts(token);
    while (std::getline(parts, item, ',')) {
      if (item.empty()) continue;
      const auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
        throw InputError("study: " + key + ": '" + item + "' is not key=value; expected e.g. '" + key +
                         " = k=152820 b=100.56' or 'model=linear kxx=6.7e5 kxy=4.5e5 ...'");
      if (!out.emplace(item.substr(0, eq), item.substr(eq + 1)).second)
        throw InputError("study: " + key + ": parameter '" + item.substr(0, eq) + "' is given twice");
    }
  }
  if (out.empty()) throw InputError("study: " + key + " is empty; expected key=value pairs (e.g. k=152820 b=100.56)");
  return out;
}

/// The typed static loads per bearing of `model` from the loads filled for it.
std::vector<Typed> typedLoads(const RotorModel& model, const std::vector<FilledStaticLoad>& filled) {
  std::vector<Typed> out(model.bearings.size());
  std::size_t f = 0;
  for (std::size_t i = 0; i < model.bearings.size() && f < filled.size(); ++i)
    if (model.bearings[i].name == filled[f].bearing) out[i][kStaticLoadParameter] = filled[f++].load;
  return out;
}

}  // namespace

RotorSystem::RotorSystem(const Registry& registry, RotorModel model, RotorSystemSettings settings)
    : registry_(registry), model_(std::move(model)), settings_(std::move(settings)) {
  filled_ = fillStaticLoads(registry_, model_);  // before the bearings exist
  typed_ = typedLoads(model_, filled_);
  const Units& in = model_.units;
  const Units& out = settings_.output;
  element_ = registry_.make<ElementTransfer>(settings_.element.key, settings_.element.params, in, settings_.element.context);
  search_ = registry_.make<EigenStrategy>(settings_.search.key, settings_.search.params, in, settings_.search.context);
  bearings_.view.resize(model_.bearings.size(), nullptr);
  for (std::size_t i = 0; i < model_.bearings.size(); ++i) {
    const BearingSpec& b = model_.bearings[i];
    addBearing(bearings_, i, b, typed_[i], b.origin + ": bearing '" + b.name + "'");
    descriptions_["bearing " + b.name] = describeBearing(b, typed_[i]);
  }
  element_id_ = describe(registry_.info<ElementTransfer>(settings_.element.key), settings_.element.params, in, out);
  descriptions_["element"] = element_id_;
  descriptions_["search"] = describe(registry_.info<EigenStrategy>(settings_.search.key), settings_.search.params, in, out);
  placements(bearings_.view);  // checks level2.move / level2.remove now
}

RotorSystem::~RotorSystem() = default;

void RotorSystem::addBearing(BearingSet& set, std::size_t index, const BearingSpec& b, const Typed& typed,
                             const std::string& context) const {
  set.owned.push_back(
      registry_.make<BearingImpedance>(b.model, withoutFilled(b.params, typed), model_.units, context, typed, "bearing " + b.name));
  if (b.pedestal) set.owned.push_back(std::make_unique<PedestalBearing>(*set.owned.back(), *b.pedestal));
  set.view[index] = set.owned.back().get();
}

std::string RotorSystem::describeBearing(const BearingSpec& b, const Typed& typed) const {
  std::string text =
      describe(registry_.info<BearingImpedance>(b.model), withoutFilled(b.params, typed), model_.units, settings_.output, typed);
  if (b.pedestal) text += describePedestal(*b.pedestal, settings_.output);
  return text;
}

std::shared_ptr<const BearingSet> RotorSystem::bearingSet(const std::map<std::string, RawParam>& revisions,
                                                          const std::string& label) {
  std::vector<BearingSpec> specs = model_.bearings;  // with the revisions in place
  std::vector<Typed> typed = typed_;
  std::vector<bool> revised(specs.size(), false), refill(specs.size(), false);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const auto it = revisions.find(specs[i].name);
    if (it == revisions.end() || it->second.text.empty()) continue;
    const std::string shown = label + ".bearing." + specs[i].name;
    auto given = parseAssignments(it->second.text, shown);
    if (const auto m = given.find("model"); m != given.end()) {
      specs[i].model = m->second;
      specs[i].params.clear();
      typed[i].clear();
      given.erase(m);
    }
    for (const auto& [k, v] : given) {  // a relative file= is relative to the study file (--set: the current directory)
      specs[i].params[k] = RawParam{v, "study key '" + shown + "' parameter " + k, it->second.base_dir};
      typed[i].erase(k);
    }
    revised[i] = true;
    const bool takes = registry_.has<BearingImpedance>(specs[i].model) &&
                       takesStaticLoad(registry_.info<BearingImpedance>(specs[i].model).schema);
    refill[i] = takes && typed[i].empty() && isAutoStaticLoad(specs[i].params);
  }
  for (const auto& [name, raw] : revisions)
    if (std::none_of(specs.begin(), specs.end(), [&](const BearingSpec& b) { return b.name == name; })) {
      std::string valid;
      for (const auto& b : specs) valid += (valid.empty() ? "" : ", ") + b.name;
      throw InputError(raw.origin + ": unknown study key '" + label + ".bearing." + name + "': the model has no bearing '" +
                       name + "'; valid: " + (valid.empty() ? "(none)" : valid));
    }
  if (std::find(revised.begin(), revised.end(), true) == revised.end()) {
    auto same = std::make_shared<BearingSet>();
    same->view = bearings_.view;
    return same;
  }
  if (std::find(refill.begin(), refill.end(), true) != refill.end()) {
    // fluid-film bearings without static_load: the static load distribution with the revisions in place
    RotorModel m = model_;
    m.bearings = specs;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      if (!revised[i]) continue;
      const BearingStatic given = m.bearings[i].statics;
      m.bearings[i].statics = BearingStatic{};
      m.bearings[i].statics.misalignment_x = given.misalignment_x;
      m.bearings[i].statics.misalignment_y = given.misalignment_y;
    }
    const auto again = typedLoads(m, fillStaticLoads(registry_, m, &refill));  // the model's own loads stay
    for (std::size_t i = 0; i < specs.size(); ++i)
      if (refill[i]) typed[i] = again[i];
  }
  auto set = std::make_shared<BearingSet>();
  set->view = bearings_.view;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (!revised[i]) continue;
    const std::string shown = label + ".bearing." + specs[i].name;
    addBearing(*set, i, specs[i], typed[i], "study key '" + shown + "'");
    descriptions_["bearing " + specs[i].name + " (" + label + ")"] =
        specs[i].model + describeParams(registry_.info<BearingImpedance>(specs[i].model).schema,
                                        withoutFilled(specs[i].params, typed[i]), model_.units, settings_.output, typed[i]) +
        (specs[i].pedestal ? describePedestal(*specs[i].pedestal, settings_.output) : "");
  }
  revised_.push_back(set);
  return set;
}

std::vector<BearingPlacement> RotorSystem::placements(const std::vector<const BearingImpedance*>& bearings) const {
  std::vector<BearingPlacement> out;
  for (std::size_t b = 0; b < bearings.size(); ++b)
    out.push_back(BearingPlacement{model_.bearings[b].name, model_.bearings[b].station, bearings[b]});
  auto find = [&](const std::string& name, const std::string& key) -> std::size_t {
    for (std::size_t i = 0; i < out.size(); ++i)
      if (out[i].name == name) return i;
    std::string valid;
    for (const auto& p : out) valid += (valid.empty() ? "" : ", ") + p.name;
    throw InputError("study: " + key + " names bearing '" + name + "'; valid: " + (valid.empty() ? "(none)" : valid));
  };
  for (const auto& m : settings_.level2_move) {
    const auto at = m.find('@');
    if (at == std::string::npos) throw InputError("study: level2.move entry '" + m + "': expected NAME@STATION");
    const std::size_t i = find(m.substr(0, at), "level2.move");
    int station = 0;
    try {
      station = std::stoi(m.substr(at + 1));
    } catch (const std::exception&) {
      throw InputError("study: level2.move entry '" + m + "': the station is not a number");
    }
    if (station < 1 || station > model_.stationCount())
      throw InputError("study: level2.move entry '" + m + "': station out of range; valid: 1.." +
                       std::to_string(model_.stationCount()));
    out[i].station = station - 1;
  }
  for (const auto& r : settings_.level2_remove) out.erase(out.begin() + long(find(r, "level2.remove")));
  return out;
}

std::unique_ptr<DampedEigenStrategy> RotorSystem::makeDampedStrategy() const {
  return registry_.make<DampedEigenStrategy>(settings_.damped.key, settings_.damped.params, model_.units,
                                             settings_.damped.context);
}

std::string RotorSystem::crossCheckKey() const {
  return settings_.damped.key == "state_space" ? "seed_newton" : "state_space";
}

std::unique_ptr<DampedEigenStrategy> RotorSystem::makeCrossCheckStrategy(const std::string& context) const {
  return registry_.make<DampedEigenStrategy>(crossCheckKey(), {}, model_.units, context);
}

void RotorSystem::requestLevelOne(double nu_max) { level1_nu_max_ = std::max(level1_nu_max_, nu_max); }

LevelOne& RotorSystem::levelOne() const {
  if (!level1_) {
    level1_ = std::make_unique<LevelOne>(model_, *element_, level1_nu_max_, element_id_);
    if (!settings_.level1_cache.empty()) level1_loaded_ = level1_->loadCache(settings_.level1_cache);
  }
  return *level1_;
}

std::string RotorSystem::levelOneReport(std::map<std::string, std::string>& info) const {
  const auto st = levelOne().cacheStats();
  std::string line = "  Level I: " + std::to_string(st.computed) + " points computed (" +
                     fixed(st.seconds_computing * 1e3, 2) + " ms), " + std::to_string(st.reused) + " reused";
  if (level1_loaded_)
    line += " (cache file " + settings_.level1_cache + ": saved " + fixed(st.seconds_saved * 1e3, 2) + " ms)";
  info["level1_points_computed"] = std::to_string(st.computed);
  info["level1_points_reused"] = std::to_string(st.reused);
  info["level1_seconds_saved"] = std::to_string(st.seconds_saved);
  if (!settings_.level1_cache.empty()) levelOne().saveCache(settings_.level1_cache);
  return line;
}

std::vector<std::string> RotorSystem::summary() const {
  const RotorModel& m = model_;
  const Units& u = settings_.output;
  const auto z = m.stationPositions();
  std::vector<std::string> out;
  out.push_back("Model '" + m.name + "' (" + m.source + "), written in '" + Units::name(m.units.system()) +
                "' units, reported in '" + Units::name(u.system()) + "'");
  out.push_back("  " + std::to_string(m.stationCount()) + " stations, " + std::to_string(m.segments.size()) +
                " segments, length " + significant(u.fromSI(Quantity::Length, z.back())) + " " + u.label(Quantity::Length) +
                ", total mass " + significant(u.fromSI(Quantity::Mass, m.totalMass())) + " " + u.label(Quantity::Mass) +
                ", " + std::to_string(m.bodies.size()) + " rigid bodies, " + std::to_string(m.bearings.size()) +
                " bearings, " + std::to_string(m.constraints.size()) + " constraints");
  for (std::size_t i = 0; i < m.bearings.size(); ++i) {
    const BearingSpec& b = m.bearings[i];
    out.push_back("  bearing '" + b.name + "' at station " + std::to_string(b.station + 1) + ": " + b.model +
                  describeParams(registry_.info<BearingImpedance>(b.model).schema, withoutFilled(b.params, typed_[i]),
                                 m.units, u, typed_[i]));
  }
  for (const auto& f : filled_)
    out.push_back("  bearing '" + f.bearing + "': static load " + significant(u.fromSI(Quantity::Force, f.load)) + " " +
                  u.label(Quantity::Force) + " (from the static load distribution, gravity along +x)");
  return out;
}

}  // namespace whirl
