#include "whirl/study/Study.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <map>
#include <new>
#include <set>

#include "StudySystems.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"

namespace whirl {

namespace fs = std::filesystem;

struct Study::Planned {
  std::string entry, name, label;
  std::unique_ptr<Analysis> analysis;
};

namespace {

/// A warning's kind: its text with every number replaced by '#' ("found # of the # modes sought
/// at # rpm" for every window and speed).
std::string warningKind(const std::string& text) {
  // Parsed by hand: GCC 12 warns falsely inside std::regex under the sanitizers.
  const auto digit = [&](std::size_t i) {
    return i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]));
  };
  std::string kind;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t j = i;
    if ((text[j] == '-' || text[j] == '+') && digit(j + 1)) ++j;
    if (!digit(j)) {
      kind += text[i++];
      continue;
    }
    while (digit(j)) ++j;
    if (j < text.size() && text[j] == '.')
      for (++j; digit(j);) ++j;
    if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < text.size() && (text[k] == '-' || text[k] == '+')) ++k;
      if (digit(k)) {
        j = k;
        while (digit(j)) ++j;
      }
    }
    kind += '#';
    i = j;
  }
  return kind;
}

/// Warnings printed once per kind per analysis. In the report of one analysis' results `r`, the
/// first warning of each kind stays, followed by how many more of that kind there are; the
/// others go (they all stay in r.warnings, i.e. results.json). A warning already given by an
/// earlier analysis of the run (`given`) is dropped from both.
void summarizeWarnings(Results& r, std::set<std::string>& given) {
  const std::string prefix = "  warning: ";
  std::map<std::string, std::size_t> first;  // kind -> report entry of its first warning
  std::map<std::string, int> more;
  std::set<std::string> here;
  std::vector<ReportEntry> report;
  for (auto& e : r.report) {
    if (e.table >= 0 || e.text.rfind(prefix, 0) != 0) {
      report.push_back(std::move(e));
      continue;
    }
    const std::string w = e.text.substr(prefix.size());
    if (given.count(w) || !here.insert(w).second) continue;  // the same warning again
    const std::string kind = warningKind(w);
    if (first.count(kind)) {
      ++more[kind];
      continue;
    }
    first[kind] = report.size();
    report.push_back(std::move(e));
  }
  for (const auto& [kind, n] : more)
    report[first[kind]].text += " (and " + std::to_string(n) + " more like it; every one in results.json)";
  r.report = std::move(report);
  std::vector<std::string> kept;
  for (auto& w : r.warnings)
    if (given.insert(w).second) kept.push_back(std::move(w));
  r.warnings = std::move(kept);
}

bool validInstanceLabel(const std::string& label) {
  if (label.empty()) return false;
  for (char c : label)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

/// The study file: the one given, else study.ini beside the model (if there is one).
std::string studyFile(const StudyOptions& o) {
  if (!o.study_path.empty()) return o.study_path;
  const fs::path beside = fs::path(o.model_path).parent_path() / "study.ini";
  return fs::exists(beside) ? beside.string() : "";
}

std::string list(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

/// The analyses of the registry that run on `kind`.
std::vector<std::string> analysesFor(const Registry& registry, const std::string& kind) {
  std::vector<std::string> out;
  for (const auto& key : registry.keys<Analysis>())
    if (registry.info<Analysis>(key).system == kind) out.push_back(key);
  return out;
}

}  // namespace

Study::Study(const Registry& registry, const StudyOptions& options) { plan(registry, options); }
Study::~Study() = default;

void Study::plan(const Registry& registry, const StudyOptions& opt) {
  kind_ = modelKind(opt.model_path);
  if (kind_ != "rotor" && kind_ != "isolated_mass")
    throw InputError(opt.model_path + ": [model] kind = '" + kind_ + "'; valid: rotor, isolated_mass");
  StudySettings s;
  auto model = study_systems::readModel(kind_, opt.model_path, s);  // an isolated mass may carry [study] tables
  const std::string study = studyFile(opt);
  if (!study.empty()) s.loadIni(study);
  for (const auto& o : opt.overrides) s.applyOverride(o);
  overrides_ = s.overrides();

  // the analyses of analysis.run
  const std::vector<std::string> valid = analysesFor(registry, kind_);
  entries_ = s.words("analysis.run", {kind_ == "rotor" ? "natural_frequencies" : "modes"});
  const std::string run_at = s.has("analysis.run") ? s.raw("analysis.run")->origin : "study: key 'analysis.run'";
  std::set<std::string> seen, running;
  std::vector<std::string> reads;  // shared sections the running analyses read
  for (const auto& entry : entries_) {
    const auto [name, label] = splitInstance(entry);
    if (entry.find('@') != std::string::npos && !validInstanceLabel(label))
      throw InputError(run_at + ": entry '" + entry +
                       "': an instance label after '@' is one or more letters, digits, '_' or '-'");
    if (!seen.insert(entry).second)
      throw InputError(run_at + ": lists '" + entry + "' twice; run an analysis again as separate "
                       "instances with their own sections, e.g. " + name + "@a, " + name + "@b");
    if (std::find(valid.begin(), valid.end(), name) == valid.end())
      throw InputError(run_at + ": entry '" + entry + "' is unknown for " +
                       (kind_ == "rotor" ? std::string("a rotor") : std::string("an isolated-mass")) + " model; valid: " +
                       list(valid) + " (each optionally as an instance NAME@LABEL; whirl analyses lists them)");
    const AnalysisInfo& info = registry.info<Analysis>(name);
    reads.insert(reads.end(), info.reads.begin(), info.reads.end());
    running.insert(name);
    RawParams raw = s.section(name);
    study_systems::checkKeys(info.schema, raw, name);
    if (!label.empty()) {
      const RawParams own = s.section(entry);
      study_systems::checkKeys(info.schema, own, entry);
      for (auto& [k, v] : own) raw[k] = v;  // the instance's own keys over the shared [name] ones
    }
    Planned p{entry, name, label, registry.make<Analysis>(name, raw, study_systems::modelUnits(model), "study [" + entry + "]")};
    analyses_.push_back(std::move(p));
  }

  // the system, then every analysis prepared against it (nothing runs yet)
  const std::string units_name = opt.output_units.empty() ? s.text("analysis.units", "") : opt.output_units;
  const Units model_units = study_systems::modelUnits(model);
  system_ = study_systems::build(registry, kind_, std::move(model), s, units_name, reads);
  for (auto& p : analyses_) p.analysis->prepare(*system_, p.entry);

  // every other section: a system section, or one of an analysis not run now, or a mistake
  const std::vector<std::string> not_run = study_systems::checkSections(registry, kind_, s, entries_, running, reads, model_units);
  header_ = study_systems::header(kind_, *system_, opt, study, s, not_run);
}

Results Study::run(Progress& progress, const std::function<void(const Results& part)>& done) {
  Results all = header_;
  std::set<std::string> given(all.warnings.begin(), all.warnings.end());
  const auto started = std::chrono::steady_clock::now();
  for (auto& p : analyses_) {
    Results r;
    try {
      r = p.analysis->run(*system_, progress);
    } catch (const Error&) {
      throw;
    } catch (const std::bad_alloc&) {
      throw Error("analysis '" + p.entry + "': memory was exhausted (std::bad_alloc) while it ran; lower its "
                  "number of points, windows or samples, or the model's size");
    } catch (const std::exception& e) {
      throw Error("analysis '" + p.entry + "': " + e.what());
    }
    summarizeWarnings(r, given);
    if (!p.label.empty()) r.report.insert(r.report.begin(), ReportEntry{-1, "[instance " + p.label + "]"});
    if (done) done(r);
    if (!p.label.empty())  // an instance: its tables are named TABLE@LABEL and titled with the label
      for (auto& t : r.tables) {
        t.name += "@" + p.label;
        t.title += " [" + p.label + "]";
      }
    all.append(std::move(r));
  }
  all.analysis_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return all;
}

}  // namespace whirl
