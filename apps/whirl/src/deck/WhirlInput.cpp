#include "WhirlInput.hpp"

#include <filesystem>
#include <map>

#include "../BearingRevision.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"

namespace whirl::deck {

void loadPart(LoadedPart& p, const std::string& model, const std::string& study, const std::vector<std::string>& overrides) {
  p.model = readModelFile(model);
  if (!std::filesystem::exists(study)) throw InputError(study + ": cannot open study file (give one with -c)");
  p.study.loadIni(study);
  for (const auto& o : overrides) p.study.applyOverride(o);
  p.study_name = study;
}

std::vector<WhirlSource> whirlSources(std::vector<LoadedPart>& parts, const Registry& registry) {
  std::vector<WhirlSource> out;
  for (auto& p : parts) {
    WhirlSource s;
    s.model = &p.model;
    s.study = &p.study;
    s.study_name = p.study_name;
    std::vector<const BearingImpedance*> view;
    for (const auto& b : p.model.bearings) {
      p.bearings.push_back(registry.make<BearingImpedance>(b.model, b.params, p.model.units, b.origin + ": bearing '" + b.name + "'"));
      s.bearings.push_back(p.bearings.back()->coefficients(0.0, 0.0));
      view.push_back(p.bearings.back().get());
    }
    LoadedPart* part = &p;
    s.level2 = [part, view, &registry](const std::string& entry) {
      for (const auto& [key, text] : part->study.values())
        if (key.find(".bearing.") != std::string::npos && text.find("model=") != std::string::npos &&
            text.find("model=linear") == std::string::npos)
          throw InputError(part->study_name + ": " + key + " = " + text +
                           ": a deck carries constant bearing coefficients only; valid: model=linear (or no model=)");
      // the shared [name] revisions, then the instance's [name@label] ones
      std::map<std::string, std::string> described;
      const std::string base = entry.substr(0, entry.find('@'));
      auto shared = app::reviseBearings(registry, part->model, view, part->study, base, base, described);
      auto own = entry == base ? shared
                               : app::reviseBearings(registry, part->model, shared->view, part->study, entry, entry, described);
      std::vector<BearingCoefficients> c;
      for (const auto* b : own->view) c.push_back(b->coefficients(0.0, 0.0));
      return c;
    };
    out.push_back(s);
  }
  return out;
}

}  // namespace whirl::deck
