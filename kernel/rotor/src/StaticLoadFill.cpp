// Static loads of load-dependent bearings from the rotor's static load distribution
// (whirl/bearing/StaticLoadParameter.hpp), computed before the bearings are made.
#include <algorithm>
#include <cctype>
#include <memory>

#include "whirl/bearing/StaticLoadParameter.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/rotor/RotorSystem.hpp"
#include "whirl/rotor/StaticLoads.hpp"

namespace whirl {

namespace {

bool pluginTakesStaticLoad(const Registry& registry, const std::string& key) {
  if (!registry.has<BearingImpedance>(key)) return false;  // making it reports the unknown key
  return takesStaticLoad(registry.info<BearingImpedance>(key).schema);
}

}  // namespace

bool isAutoStaticLoad(const RawParams& params) {
  const auto it = params.find(kStaticLoadParameter);
  if (it == params.end()) return true;
  std::string t = it->second.text;
  t.erase(std::remove_if(t.begin(), t.end(), [](unsigned char c) { return std::isspace(c) != 0; }), t.end());
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return t == kStaticLoadAuto;
}

double rigidSupportStiffness(const RotorModel& model) {
  double EI = 0.0, L = 0.0;
  for (int s = 0; s < int(model.segments.size()); ++s) {
    const SegmentSection sec = model.section(s);
    EI = std::max(EI, sec.EI);
    L += sec.length;
  }
  return 1e6 * 48.0 * EI / (L * L * L);
}

std::vector<FilledStaticLoad> fillStaticLoads(const Registry& registry, RotorModel& model,
                                              const std::vector<bool>* candidates) {
  const std::size_t n = model.bearings.size();
  std::vector<bool> takes(n, false), fill(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    takes[i] = pluginTakesStaticLoad(registry, model.bearings[i].model);
    fill[i] = takes[i] && isAutoStaticLoad(model.bearings[i].params) && (!candidates || (*candidates)[i]);
  }
  if (std::find(takes.begin(), takes.end(), true) == takes.end()) return {};
  const double rigid = rigidSupportStiffness(model);
  for (std::size_t i = 0; i < n; ++i) {
    if (!takes[i]) continue;
    BearingStatic& st = model.bearings[i].statics;
    const auto& ped = model.bearings[i].pedestal;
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
    owned.push_back(registry.make<BearingImpedance>(b.model, b.params, model.units, b.origin + ": bearing '" + b.name + "'", {},
                                                   "bearing " + b.name));
    if (b.pedestal) owned.push_back(std::make_unique<PedestalBearing>(*owned.back(), *b.pedestal));
    view[i] = owned.back().get();
  }
  const StaticLoadResult r = staticLoads(model, view);
  std::vector<FilledStaticLoad> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!fill[i]) continue;
    const BearingSpec& b = model.bearings[i];
    const double W = r.bearings[i].load_x;
    if (!(W > 0.0))
      throw InputError(b.origin + ": bearing '" + b.name + "' (" + b.model + "): the static load distribution gives it " +
                       significant(model.units.fromSI(Quantity::Force, W)) + " " + model.units.label(Quantity::Force) +
                       " along +x (gravity); a load-dependent bearing needs a positive static load: give static_load");
    out.push_back({b.name, W});
  }
  return out;
}

}  // namespace whirl
