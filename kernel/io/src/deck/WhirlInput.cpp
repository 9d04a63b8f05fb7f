#include "whirl/io/deck/WhirlInput.hpp"

#include <filesystem>
#include <map>

#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"
#include "whirl/rotor/RotorSystem.hpp"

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
    p.system = std::make_unique<RotorSystem>(registry, p.model, RotorSystemSettings{});
    for (const auto* b : p.system->bearings()) s.bearings.push_back(b->coefficients(0.0, 0.0));
    LoadedPart* part = &p;
    s.level2 = [part](const std::string& entry) {
      for (const auto& [key, text] : part->study.values())
        if (key.find(".bearing.") != std::string::npos && text.find("model=") != std::string::npos &&
            text.find("model=linear") == std::string::npos)
          throw InputError(part->study_name + ": " + key + " = " + text +
                           ": a deck carries constant bearing coefficients only; valid: model=linear (or no model=)");
      // the shared [name] revisions, then the instance's [name@label] ones
      std::map<std::string, RawParam> revisions;
      const auto [base, label] = splitInstance(entry);
      for (const std::string& sec : {base, entry})
        for (const auto& [key, raw] : part->study.section(sec))
          if (key.rfind("bearing.", 0) == 0) revisions[key.substr(8)] = raw;
      const auto set = part->system->bearingSet(revisions, entry);
      std::vector<BearingCoefficients> c;
      for (const auto* b : set->view) c.push_back(b->coefficients(0.0, 0.0));
      return c;
    };
    out.push_back(s);
  }
  return out;
}

}  // namespace whirl::deck
