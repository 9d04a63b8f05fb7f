#include "StudySystems.hpp"

#include <algorithm>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/io/ModelReader.hpp"
#include "whirl/isolator/IsolatedMassSystem.hpp"
#include "whirl/isolator/ShockSpectrum.hpp"
#include "whirl/rotor/RotorSystem.hpp"
#include "whirl/study/Sections.hpp"

#ifndef WHIRL_VERSION
#define WHIRL_VERSION "unknown"
#endif

namespace whirl::study_systems {

namespace {

bool contains(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

/// A shared section validated against its declaration (Sections.hpp): unknown keys are errors naming the
/// keys it has.
ParamSet section(const StudySettings& s, const std::string& name, const Units& units) {
  const ParamSchema& schema = studySection(name).schema;
  const RawParams raw = s.section(name);
  checkKeys(schema, raw, name);
  return schema.validate(raw, units, "study [" + name + "]");
}

/// The plugin key a selection section names (its declared default if the study gives none).
std::string selected(const StudySettings& s, const std::string& name) {
  const ParamSpec& key = studySection(name).schema.specs().front();
  return s.text(name + "." + key.name, key.default_value.value_or(""));
}

/// Where the plugin of a selection section is chosen, for its messages: the origin of its key
/// ("study.ini:4: key 'element.model'"), or "study [name]" for the default.
std::string selectedAt(const StudySettings& s, const std::string& name) {
  const auto raw = s.raw(name + "." + studySection(name).schema.specs().front().name);
  return raw ? raw->origin : "study [" + name + "]";
}

}  // namespace

void checkKeys(const ParamSchema& schema, const RawParams& raw, const std::string& sec) {
  for (const auto& [key, value] : raw) {
    if (schema.find(key)) continue;
    std::string valid;
    for (const auto& spec : schema.specs()) valid += (valid.empty() ? "" : ", ") + sec + "." + spec.name;
    throw InputError(value.origin + ": unknown study key '" + sec + "." + key + "'; keys of this section: " +
                     (valid.empty() ? "(none)" : valid));
  }
}

namespace {

Units outputUnits(const std::string& name, const Units& model) {
  return name.empty() ? model : Units(Units::parse(name), model.gravitySI());
}

std::unique_ptr<AnalysisSystem> buildRotor(const Registry& registry, RotorModel model, const StudySettings& s,
                                           const std::string& units, const std::vector<std::string>& reads) {
  RotorSystemSettings rs;
  rs.output = outputUnits(units, model.units);
  rs.element = {selected(s, "element"), s.section("element", {"model"}), selectedAt(s, "element")};
  rs.search = {selected(s, "search"), s.section("search", {"method"}), selectedAt(s, "search")};
  if (contains(reads, "damped_search"))
    rs.damped = {selected(s, "damped_search"), s.section("damped_search", {"method"}), selectedAt(s, "damped_search")};
  if (contains(reads, "level1")) rs.level1_cache = section(s, "level1", model.units).text("cache");
  if (contains(reads, "level2")) {
    const ParamSet p = section(s, "level2", model.units);
    rs.level2_move = p.words("move");
    rs.level2_remove = p.words("remove");
  }
  return std::make_unique<RotorSystem>(registry, std::move(model), std::move(rs));
}

std::unique_ptr<AnalysisSystem> buildIsolator(const Registry& registry, isolator::IsolatedMassFile file, const StudySettings& s,
                                              const std::string& units) {
  using namespace isolator;
  IsolatedMassModel& m = file.model;
  const Units& mu = m.units;
  IsolatedMassSettings is;
  is.output = outputUnits(units, mu);
  {  // [damping]: modal damping of the study, overriding the model's
    const ParamSet p = section(s, "damping", mu);
    const int given = int(p.has("ratio")) + int(p.has("ratios")) + int(p.has("q")) + int(p.has("qs"));
    if (given > 1) throw InputError("study [damping]: give one of ratio, ratios, q, qs");
    if (given == 1) {
      ModalDampingSpec spec;
      if (p.has("ratio")) spec.ratios = {p.real("ratio")};
      if (p.has("q")) spec.ratios = {0.5 / p.real("q")};
      if (p.has("ratios")) spec.ratios = p.reals("ratios");
      if (p.has("qs"))
        for (double q : p.reals("qs")) spec.ratios.push_back(0.5 / q);
      spec.origin = "study [damping]";
      m.modal_damping = spec;
    }
  }
  {
    const ParamSet p = section(s, "srs", mu);
    is.srs = SrsSettings{p.real("f_min_hz"), p.real("f_max_hz"), int(p.integer("points_per_octave")), p.real("q")};
    srsFrequencies(is.srs.f_min, is.srs.f_max, is.srs.points_per_octave);  // validate now
  }
  is.write_histories = section(s, "output", mu).boolean("histories");
  is.integrator = selected(s, "integrator");
  is.integrator_params = s.section("integrator", {"method"});
  is.integrator_section = !s.section("integrator").empty();
  return std::make_unique<IsolatedMassSystem>(registry, std::move(m), std::move(is));
}

/// Sections every run of `kind` reads (validated by whoever reads them).
std::vector<std::string> runWideSections(const std::string& kind) {
  if (kind == "rotor") return {"analysis", "element", "search", "deck"};
  return {"analysis", "damping", "srs", "output", "integrator"};
}

}  // namespace

Model readModel(const std::string& kind, const std::string& path, StudySettings& s) {
  if (kind == "rotor") return readModelFile(path);
  isolator::IsolatedMassFile f = isolator::readIsolatedMassFile(path);
  for (const auto& e : f.study) s.set(e.key, e.value, e.origin, e.base_dir);
  return f;
}

const Units& modelUnits(const Model& m) {
  if (const auto* r = std::get_if<RotorModel>(&m)) return r->units;
  return std::get<isolator::IsolatedMassFile>(m).model.units;
}

std::unique_ptr<AnalysisSystem> build(const Registry& registry, const std::string& kind, Model model,
                                      const StudySettings& s, const std::string& units,
                                      const std::vector<std::string>& reads) {
  if (kind == "rotor") return buildRotor(registry, std::move(std::get<RotorModel>(model)), s, units, reads);
  return buildIsolator(registry, std::move(std::get<isolator::IsolatedMassFile>(model)), s, units);
}

std::vector<std::string> checkSections(const Registry& registry, const std::string& kind, const StudySettings& s,
                                       const std::vector<std::string>& entries, const std::set<std::string>& running,
                                       const std::vector<std::string>& reads, const Units& units) {
  const std::vector<std::string> wide = runWideSections(kind);
  std::vector<std::string> noted;
  std::set<std::string> read_sections(wide.begin(), wide.end());
  read_sections.erase("deck");  // only a converted deck's printout controls
  if (kind != "rotor") read_sections = {"analysis", "output"};
  for (const auto& e : entries) read_sections.insert(e);
  for (const auto& r : reads) read_sections.insert(r);
  const std::string sections_read = [&] {
    std::string l;
    for (const auto& r : read_sections) l += (l.empty() ? "" : ", ") + r;
    return l;
  }();
  for (const auto& [key, raw] : s.section("analysis", {"run", "units"}))
    throw InputError(raw.origin + ": unknown study key 'analysis." + key + "'; keys of this section: analysis.run, analysis.units");
  for (const auto& sec : s.sections()) {
    if (contains(wide, sec) || contains(reads, sec)) continue;
    const RawParams keys = s.section(sec);
    const auto first = keys.begin();
    const auto [base, label] = splitInstance(sec);
    const bool analysis = registry.has<Analysis>(base) && registry.info<Analysis>(base).system == kind;
    if (analysis && running.count(base)) {
      if (label.empty() || contains(entries, sec)) continue;  // shared defaults, or a listed instance
      throw InputError(first->second.origin + ": unknown study key '" + sec + "." + first->first + "'; [" + sec +
                       "] is an instance that analysis.run does not list (entries: " + [&] {
                         std::string l;
                         for (const auto& e : entries) l += (l.empty() ? "" : ", ") + e;
                         return l;
                       }() + ")");
    }
    const bool shared = kind == "rotor" && (sec == "damped_search" || sec == "level1" || sec == "level2");
    if (!analysis && !shared)
      throw InputError(first->second.origin + ": unknown study key '" + sec + "." + first->first +
                       "'; no analysis or plugin of this run reads [" + sec + "]; sections read: " + sections_read);
    for (const auto& [k, raw] : keys)  // a value given for this run must be read
      if (s.fromCommandLine(sec + "." + k))
        throw InputError(raw.origin + ": unknown study key '" + sec + "." + k + "'; no analysis or plugin of this run reads [" +
                         sec + "]; sections read: " + sections_read);
    if (analysis) {  // typos never pass, even in a section not run now
      try {
        checkKeys(registry.info<Analysis>(base).schema, keys, sec);
        registry.info<Analysis>(base).schema.validate(keys, units, "study [" + sec + "]");
      } catch (const InputError& e) {
        throw InputError(std::string(e.what()) + " (in the settings of '" + sec + "', which is not in analysis.run)");
      }
    }
    noted.push_back(sec);
  }
  return noted;
}

Results header(const std::string& kind, const AnalysisSystem& system, const StudyOptions& o, const std::string& study,
               const StudySettings& s, const std::vector<std::string>& not_run) {
  Results h;
  h.settings = s.values();
  h.info["whirl_version"] = WHIRL_VERSION;
  h.info["model_file"] = o.model_path;
  h.info["study_file"] = study;
  h.info["output_units"] = Units::name(system.outputUnits().system());
  h.line(std::string("Whirl ") + WHIRL_VERSION);
  if (kind == "rotor") {
    const auto& r = dynamic_cast<const RotorSystem&>(system);
    h.info["model"] = r.model().name;
    h.info["model_units"] = Units::name(r.model().units.system());
    std::string not_read;
    for (const auto& sec : not_run) not_read += (not_read.empty() ? "[" : ", [") + sec + "]";
    if (!not_read.empty()) h.info["study_sections_not_read"] = not_read;
    const Units& u = r.outputUnits();
    for (const auto& f : r.filledStaticLoads())
      h.info["static_load_" + f.bearing + "_" + u.label(Quantity::Force)] = std::to_string(u.fromSI(Quantity::Force, f.load));
    for (auto& l : r.summary()) h.line(std::move(l));
    h.line("  study: " + (study.empty() ? std::string("(defaults)") : study));
    if (!not_read.empty()) h.line("  note: not read (sections of analyses not run now): " + not_read);
    h.plugins = r.descriptions();
  } else {
    const auto& iso = dynamic_cast<const isolator::IsolatedMassSystem&>(system);
    const Units& u = iso.outputUnits();
    h.info["model"] = iso.model().name;
    h.info["model_kind"] = "isolated_mass";
    h.info["model_units"] = Units::name(iso.model().units.system());
    h.info["gravity"] = significant(u.fromSI(Quantity::Acceleration, iso.model().units.gravitySI()), 10) + " " +
                        u.label(Quantity::Acceleration);
    for (const auto& w : iso.model().warnings) h.warnings.push_back(w);
    for (auto& l : iso.summary(study)) h.line(std::move(l));
    h.plugins = iso.descriptions();
  }
  for (const auto& [role, text] : h.plugins) h.line("  " + role + ": " + text);
  h.line("");
  if (kind != "rotor") {
    h.add(dynamic_cast<const isolator::IsolatedMassSystem&>(system).isolatorTable());
    h.line("");
  }
  return h;
}

}  // namespace whirl::study_systems
