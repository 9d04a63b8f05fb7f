#include "BearingRevision.hpp"

#include <sstream>

#include "ParamText.hpp"
#include "StaticLoadFill.hpp"
#include "whirl/rotor/Pedestal.hpp"
#include "whirl/core/Error.hpp"

namespace whirl::app {

namespace {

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

}  // namespace

std::shared_ptr<const BearingSet> reviseBearings(const Registry& registry, const RotorModel& model,
                                                 const std::vector<const BearingImpedance*>& base, Settings& s,
                                                 const std::string& section, const std::string& label,
                                                 std::map<std::string, std::string>& described,
                                                 const Units* shown_units) {
  auto set = std::make_shared<BearingSet>();
  set->view = base;
  std::vector<BearingSpec> bearings = model.bearings;  // with the revisions in place
  std::vector<bool> revised(model.bearings.size(), false);
  for (std::size_t i = 0; i < model.bearings.size(); ++i) {
    const BearingSpec& spec = model.bearings[i];
    const std::string key = section + ".bearing." + spec.name;
    const std::optional<RawParam> entry = s.raw(key);
    if (!entry || entry->text.empty()) continue;
    const std::string shown = label + ".bearing." + spec.name;
    auto given = parseAssignments(entry->text, shown);
    if (const auto m = given.find("model"); m != given.end()) {
      bearings[i].model = m->second;
      bearings[i].params.clear();
      given.erase(m);
    }
    for (const auto& [k, v] : given)  // a relative file= is relative to the study file (--set: the current directory)
      bearings[i].params[k] = RawParam{v, "study key '" + shown + "' parameter " + k, entry->base_dir};
    revised[i] = true;
  }
  fillRevisedStaticLoads(registry, model, bearings, revised);  // fluid-film bearings without static_load
  for (std::size_t i = 0; i < model.bearings.size(); ++i) {
    if (!revised[i]) continue;
    const BearingSpec& spec = model.bearings[i];
    const std::string& plugin = bearings[i].model;
    const RawParams& params = bearings[i].params;
    const std::string shown = label + ".bearing." + spec.name;
    const std::string context = "study key '" + shown + "'";
    set->owned.push_back(registry.make<BearingImpedance>(plugin, params, model.units, context));
    std::string text_out =
        plugin + describeParams(registry.info<BearingImpedance>(plugin).schema, params, model.units,
                                shown_units ? *shown_units : model.units);
    if (i < model.bearing_pedestals.size() && model.bearing_pedestals[i]) {
      set->owned.push_back(std::make_unique<PedestalBearing>(*set->owned.back(), *model.bearing_pedestals[i]));
      text_out += describePedestal(*model.bearing_pedestals[i], shown_units ? *shown_units : model.units);
    }
    set->view[i] = set->owned.back().get();
    described["bearing " + spec.name + " (" + label + ")"] = text_out;
  }
  return set;
}

}  // namespace whirl::app
