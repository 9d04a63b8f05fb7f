#include "StaticLoadFill.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <sstream>

#include "whirl/rotor/StaticLoads.hpp"
#include "whirl/rotor/Pedestal.hpp"
#include "whirl/bearing/StaticLoadParameter.hpp"
#include "whirl/core/Error.hpp"

namespace whirl::app {

namespace {

bool isAuto(const RawParams& params) {
  const auto it = params.find(kStaticLoadParameter);
  if (it == params.end()) return true;
  std::string t = it->second.text;
  t.erase(std::remove_if(t.begin(), t.end(), [](unsigned char c) { return std::isspace(c) != 0; }), t.end());
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return t == kStaticLoadAuto;
}

bool pluginTakesStaticLoad(const Registry& registry, const std::string& key) {
  const auto keys = registry.keys<BearingImpedance>();
  if (std::find(keys.begin(), keys.end(), key) == keys.end()) return false;  // make() reports it
  return takesStaticLoad(registry.info<BearingImpedance>(key).schema);
}

std::string exactText(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

std::string shortText(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

}  // namespace

double rigidSupportStiffness(const RotorModel& model) {
  double EI = 0.0, L = 0.0;
  for (int s = 0; s < int(model.segments.size()); ++s) {
    const SegmentSection sec = model.section(s);
    EI = std::max(EI, sec.EI);
    L += sec.length;
  }
  return 1e6 * 48.0 * EI / (L * L * L);
}

std::vector<FilledStaticLoad> fillStaticLoads(const Registry& registry, RotorModel& model) {
  const std::size_t n = model.bearings.size();
  std::vector<bool> takes(n, false), fill(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    takes[i] = pluginTakesStaticLoad(registry, model.bearings[i].model);
    fill[i] = takes[i] && isAuto(model.bearings[i].params);
  }
  if (std::find(takes.begin(), takes.end(), true) == takes.end()) return {};
  model.bearing_statics.resize(n);
  model.bearing_pedestals.resize(n);
  const double rigid = rigidSupportStiffness(model);
  for (std::size_t i = 0; i < n; ++i) {
    if (!takes[i]) continue;
    BearingStatic& st = model.bearing_statics[i];
    const auto& ped = model.bearing_pedestals[i];
    if (!st.k) st.k = ped ? rigid * ped->k / (rigid + ped->k) : rigid;
    if (!st.k_theta) st.k_theta = 0.0;
  }
  if (std::find(fill.begin(), fill.end(), true) == fill.end()) return {};

  // the other bearings: their stiffness at rest (in series with their pedestals), as in a study
  std::vector<std::unique_ptr<BearingImpedance>> owned;
  std::vector<const BearingImpedance*> view(n, nullptr);
  for (std::size_t i = 0; i < n; ++i) {
    if (takes[i]) continue;
    const BearingSpec& b = model.bearings[i];
    owned.push_back(registry.make<BearingImpedance>(b.model, b.params, model.units, b.origin + ": bearing '" + b.name + "'"));
    if (model.bearing_pedestals[i]) owned.push_back(std::make_unique<PedestalBearing>(*owned.back(), *model.bearing_pedestals[i]));
    view[i] = owned.back().get();
  }
  const StaticLoadResult r = staticLoads(model, view);
  std::vector<FilledStaticLoad> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!fill[i]) continue;
    BearingSpec& b = model.bearings[i];
    const double W = r.bearings[i].load_x;
    if (!(W > 0.0))
      throw InputError(b.origin + ": bearing '" + b.name + "' (" + b.model + "): the static load distribution gives it " +
                       shortText(model.units.fromSI(Quantity::Force, W)) + " " + model.units.label(Quantity::Force) +
                       " along +x (gravity); a load-dependent bearing needs a positive static load: give static_load");
    b.params[kStaticLoadParameter] =
        RawParam{exactText(model.units.fromSI(Quantity::Force, W)), b.origin + " static_load (static load distribution)", ""};
    out.push_back({b.name, W});
  }
  return out;
}

void fillRevisedStaticLoads(const Registry& registry, const RotorModel& model, std::vector<BearingSpec>& bearings,
                            const std::vector<bool>& revised) {
  bool any = false;
  for (std::size_t i = 0; i < bearings.size(); ++i)
    any = any || (revised[i] && pluginTakesStaticLoad(registry, bearings[i].model) && isAuto(bearings[i].params));
  if (!any) return;
  RotorModel m = model;
  m.bearings = bearings;
  m.bearing_statics.resize(bearings.size());
  for (std::size_t i = 0; i < bearings.size(); ++i) {
    if (!revised[i]) continue;
    const BearingStatic given = m.bearing_statics[i];
    m.bearing_statics[i] = BearingStatic{};
    m.bearing_statics[i].misalignment_x = given.misalignment_x;
    m.bearing_statics[i].misalignment_y = given.misalignment_y;
  }
  fillStaticLoads(registry, m);
  for (std::size_t i = 0; i < bearings.size(); ++i)
    if (revised[i]) bearings[i].params = m.bearings[i].params;
}

}  // namespace whirl::app
