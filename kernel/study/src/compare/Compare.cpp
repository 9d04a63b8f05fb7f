#include "whirl/study/compare/Compare.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "whirl/io/ResultWriter.hpp"
#include "whirl/io/StudySettings.hpp"
#include "whirl/study/RunToFolder.hpp"
#include "whirl/study/compare/Comparison.hpp"
#include "whirl/study/compare/MarkdownTable.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/Files.hpp"

namespace whirl::compare {

namespace fs = std::filesystem;

namespace {

/// The study's settings (study file and --set), to see which plugins it selects.
StudySettings baseSettings(const StudyOptions& run) {
  StudySettings s;
  std::string study = run.study_path;
  if (study.empty()) {
    const fs::path beside = fs::path(run.model_path).parent_path() / "study.ini";
    if (fs::exists(beside)) study = beside.string();
  }
  if (!study.empty()) s.loadIni(study);
  for (const auto& o : run.overrides) s.applyOverride(o);
  return s;
}

StudyOptions optionsFor(const CompareOptions& o, const Combination& c, std::size_t index) {
  StudyOptions r = o.run;
  for (const auto& v : c.overrides()) r.overrides.push_back(v);
  std::ostringstream dir;
  dir << std::setw(2) << std::setfill('0') << index + 1;
  r.output_dir = (fs::path(o.output_dir) / "runs" / dir.str()).string();
  return r;
}

/// True if `a` declares a table with quantities compare follows.
bool followed(const AnalysisInfo& a) {
  for (const auto& t : a.tables) {
    if (t->compare == CompareRows::None) continue;
    for (const auto& c : t->columns)
      if (c.tracked) return true;
  }
  return false;
}

/// The analyses (of `kind` models) compare follows, comma separated.
std::string followedAnalyses(const Registry& registry, const std::string& kind) {
  std::string list;
  for (const auto& key : registry.keys<Analysis>()) {
    const AnalysisInfo& a = registry.info<Analysis>(key);
    if (a.system == kind && followed(a)) list += (list.empty() ? "" : ", ") + key;
  }
  return list;
}

/// The entries of analysis.run that compare cannot follow (their tables declare no compared
/// quantity: listings, response curves); InputError if it can follow none of them.
std::vector<std::string> unfollowedEntries(const Registry& registry, const std::vector<std::string>& entries,
                                           const std::string& kind) {
  std::vector<std::string> out;
  for (const auto& e : entries)
    if (!followed(registry.info<Analysis>(e.substr(0, e.find('@'))))) out.push_back(e);
  if (!entries.empty() && out.size() == entries.size()) {
    std::string run;
    for (const auto& e : entries) run += (run.empty() ? "" : ", ") + e;
    throw InputError("whirl compare: none of the analyses of this run (" + run +
                     ") has a quantity compare follows; it compares " + followedAnalyses(registry, kind) +
                     " (the columns marked 'compared' in docs/reference/analyses.md)");
  }
  return out;
}

/// InputError unless every --reference pair is section.key=value, at most one of
/// --reference and --exact is given and no --set names a varied key.
void checkReferenceOptions(const CompareOptions& o) {
  for (const auto& r : o.reference)
    if (r.find('=') == std::string::npos) throw InputError("--reference '" + r + "': expected section.key=value");
  if (!o.exact_file.empty() && !o.reference.empty())
    throw InputError("whirl compare: give either --reference or --exact, not both");
  for (const auto& a : o.axes)
    for (const auto& s : o.run.overrides)
      if (s.substr(0, s.find('=')) == a.key)
        throw InputError("--vary " + a.key + " and --set " + s + " name the same key; a varied key takes its values "
                         "from --vary only");
}

/// The reference: the exact-values file, the combination --reference names, or else the
/// last (most refined) combination.
Reference chooseReference(const CompareOptions& o, const std::vector<Combination>& combos) {
  Reference reference;
  if (!o.exact_file.empty()) {
    reference.exact = readExactValues(o.exact_file);
    reference.description = "exact values from " + o.exact_file;
  } else {
    reference.combination = o.reference.empty() ? int(combos.size()) - 1 : namedReference(combos, o.reference);
    const std::string label = combos[std::size_t(reference.combination)].label();
    reference.description = (o.reference.empty() ? "the most refined combination: " : "combination: ") + label;
  }
  return reference;
}

/// Reads and checks every combination's study before anything runs (InputError naming the
/// combination); returns the analysis.run entries compare cannot follow, comma separated, and
/// sets `kind` to the model's kind. InputError if it can follow none of them.
std::string checkCombinations(const Registry& registry, const CompareOptions& o, const std::vector<Combination>& combos,
                              std::string& kind) {
  std::vector<std::string> entries;  // every analysis.run entry of any combination, in order
  for (std::size_t c = 0; c < combos.size(); ++c) {
    try {
      const Study check(registry, optionsFor(o, combos[c], c));
      kind = check.kind();
      for (const auto& e : check.entries())
        if (std::find(entries.begin(), entries.end(), e) == entries.end()) entries.push_back(e);
    } catch (const InputError& e) {
      throw InputError("combination " + std::to_string(c + 1) + " of " + std::to_string(combos.size()) + " (" +
                       combos[c].label() + "): " + e.what());
    }
  }
  std::string not_compared;
  for (const auto& e : unfollowedEntries(registry, entries, kind)) not_compared += (not_compared.empty() ? "" : ", ") + e;
  return not_compared;
}

/// Runs every combination into runs/NN/ (its report in report.txt); a numerical failure is
/// kept as the run's outcome.
std::vector<RunOutcome> runAll(const Registry& registry, const CompareOptions& o,
                               const std::vector<Combination>& combos, Progress& progress) {
  std::vector<RunOutcome> runs(combos.size());
  ProgressTask task(progress, "compare: " + std::to_string(combos.size()) + " combinations", combos.size());
  for (std::size_t c = 0; c < combos.size(); ++c) {
    const StudyOptions r = optionsFor(o, combos[c], c);
    createFolder(r.output_dir);
    const std::string report_file = (fs::path(r.output_dir) / "report.txt").string();
    std::ostringstream report;  // written whole once the run ends, also when it fails
    try {
      const Results rec = runToFolder(registry, r, report);
      runs[c].values = resultValues(rec);
      runs[c].evaluations = rec.evaluations;
      runs[c].seconds = rec.analysis_seconds;
      runs[c].warnings = rec.warnings;
    } catch (const NumericalError& e) {
      runs[c].failure = e.what();
    } catch (...) {
      writeFileAtomically(report_file, report.str());
      throw;
    }
    writeFileAtomically(report_file, report.str());
    task.step();
  }
  return runs;
}

/// Keeps the comparison rows whose quantity id contains one of the --only texts (InputError
/// if none does).
void keepOnly(std::vector<std::vector<Cell>>& rows, const std::vector<std::string>& only) {
  rows.erase(std::remove_if(rows.begin(), rows.end(),
                            [&only](const std::vector<Cell>& row) {
                              const std::string& id = std::get<std::string>(row.front());
                              return std::none_of(only.begin(), only.end(), [&id](const std::string& text) {
                                return id.find(text) != std::string::npos;
                              });
                            }),
             rows.end());
  if (rows.empty()) throw InputError("--only: no quantity id contains the given text; see an unfiltered compare.csv");
}

/// The record of compare.json: files, reference, varied and set keys, warnings and both tables.
Results compareRecord(const CompareOptions& o, const Reference& reference, const ComparisonTables& tables,
                      const std::vector<RunOutcome>& runs, const std::string& not_compared) {
  Results record;
  record.info["model_file"] = o.run.model_path;
  record.info["study_file"] = o.run.study_path;
  record.info["reference"] = reference.description;
  for (std::size_t a = 0; a < o.axes.size(); ++a) {
    std::string list;
    for (const auto& v : o.axes[a].values) list += (list.empty() ? "" : ",") + v;
    record.settings["vary " + o.axes[a].key] = list;
  }
  for (const auto& s : o.run.overrides) record.settings["set " + s.substr(0, s.find('='))] = s.substr(s.find('=') + 1);
  if (!not_compared.empty()) record.info["not_compared"] = not_compared;
  for (const auto& id : tables.unused_exact) record.warnings.push_back("exact value never produced: " + id);
  if (reference.combination >= 0 && !runs[std::size_t(reference.combination)].failure.empty())
    record.warnings.push_back("the reference combination failed: nothing could be compared with it");
  for (std::size_t c = 0; c < runs.size(); ++c)
    if (!runs[c].failure.empty()) record.warnings.push_back("combination " + std::to_string(c + 1) + " failed: " + runs[c].failure);
  record.tables = {tables.combinations, tables.comparison};
  return record;
}

/// The text of compare.md: model, study and reference, both tables, the note on what is not
/// compared (`followed_list`: what compare follows), the warnings.
std::string compareMarkdown(const CompareOptions& o, const Reference& reference, const ComparisonTables& tables,
                            const std::string& not_compared, const std::string& followed_list,
                            const std::vector<std::string>& warnings) {
  std::ostringstream md;
  md << "Model `" << o.run.model_path << "`";
  if (!o.run.study_path.empty()) md << ", study `" << o.run.study_path << "`";
  md << "; reference: " << reference.description << ".\n\n";
  for (const auto& t : {tables.combinations, tables.comparison}) {
    md << "**" << t.title << "**\n\n";
    writeMarkdown(t, md);
    md << "\n";
  }
  if (!not_compared.empty())
    md << "- note: not compared (their tables hold no quantity compare follows: listings, response curves): "
       << not_compared << "; compare follows " << followed_list << "\n";
  for (const auto& w : warnings) md << "- warning: " << w << "\n";
  return md.str();
}

}  // namespace

int runComparison(const Registry& registry, const CompareOptions& o, std::ostream& out, Progress& progress,
                  std::ostream* notes) {
  checkReferenceOptions(o);
  const StudySettings base = baseSettings(o.run);
  if (notes)
    for (const auto& n : base.overrides()) *notes << "whirl: note: " << n << "\n";
  const std::vector<Combination> combos =
      combinations(o.axes, registry, [&base](const std::string& key) { return base.has(key) ? base.text(key, "") : ""; });
  const Reference reference = chooseReference(o, combos);
  std::string kind;
  const std::string not_compared = checkCombinations(registry, o, combos, kind);

  out << "Whirl compare: " << o.run.model_path << ", " << combos.size() << " combinations; reference: "
      << reference.description << "\n";
  std::vector<RunOutcome> runs = runAll(registry, o, combos, progress);

  ComparisonTables tables = compareRuns(o.axes, combos, runs, reference);
  if (!o.only.empty()) keepOnly(tables.comparison.rows, o.only);
  createFolder(o.output_dir);
  const fs::path dir(o.output_dir);
  writeCsv(tables.comparison, (dir / "compare.csv").string());
  writeCsv(tables.combinations, (dir / "combinations.csv").string());
  const Results record = compareRecord(o, reference, tables, runs, not_compared);
  writeJson(record, (dir / "compare.json").string());

  const std::string md = compareMarkdown(o, reference, tables, not_compared, followedAnalyses(registry, kind),
                                          record.warnings);
  writeFileAtomically((dir / "compare.md").string(), md);
  out << "\n" << md << "\nResults written to " << o.output_dir
      << "/ (compare.md, compare.csv, combinations.csv, compare.json; every run in runs/NN/)\n";
  return 0;
}

}  // namespace whirl::compare
