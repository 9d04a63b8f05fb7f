#include "whirl/study/compare/Compare.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "whirl/io/ResultWriter.hpp"
#include "whirl/io/StudySettings.hpp"
#include "whirl/study/RunToFolder.hpp"
#include "whirl/study/compare/Comparison.hpp"
#include "whirl/study/compare/MarkdownTable.hpp"
#include "whirl/core/Error.hpp"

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

/// InputError unless every --reference pair is section.key=value and at most one of
/// --reference and --exact is given.
void checkReferenceOptions(const CompareOptions& o) {
  for (const auto& r : o.reference)
    if (r.find('=') == std::string::npos) throw InputError("--reference '" + r + "': expected section.key=value");
  if (!o.exact_file.empty() && !o.reference.empty())
    throw InputError("whirl compare: give either --reference or --exact, not both");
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
/// combination).
void checkCombinations(const Registry& registry, const CompareOptions& o, const std::vector<Combination>& combos) {
  for (std::size_t c = 0; c < combos.size(); ++c) {
    try {
      const Study check(registry, optionsFor(o, combos[c], c));
    } catch (const InputError& e) {
      throw InputError("combination " + std::to_string(c + 1) + " of " + std::to_string(combos.size()) + " (" +
                       combos[c].label() + "): " + e.what());
    }
  }
}

/// Runs every combination into runs/NN/ (its report in report.txt); a numerical failure is
/// kept as the run's outcome.
std::vector<RunOutcome> runAll(const Registry& registry, const CompareOptions& o,
                               const std::vector<Combination>& combos, Progress& progress) {
  std::vector<RunOutcome> runs(combos.size());
  ProgressTask task(progress, "compare: " + std::to_string(combos.size()) + " combinations", combos.size());
  for (std::size_t c = 0; c < combos.size(); ++c) {
    const StudyOptions r = optionsFor(o, combos[c], c);
    fs::create_directories(r.output_dir);
    std::ofstream report((fs::path(r.output_dir) / "report.txt").string());
    try {
      const Results rec = runToFolder(registry, r, report);
      runs[c].values = resultValues(rec);
      runs[c].evaluations = rec.evaluations;
      runs[c].seconds = rec.analysis_seconds;
      runs[c].warnings = rec.warnings;
    } catch (const NumericalError& e) {
      runs[c].failure = e.what();
    }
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
                      const std::vector<RunOutcome>& runs) {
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
  for (const auto& id : tables.unused_exact) record.warnings.push_back("exact value never produced: " + id);
  if (reference.combination >= 0 && !runs[std::size_t(reference.combination)].failure.empty())
    record.warnings.push_back("the reference combination failed: nothing could be compared with it");
  for (std::size_t c = 0; c < runs.size(); ++c)
    if (!runs[c].failure.empty()) record.warnings.push_back("combination " + std::to_string(c + 1) + " failed: " + runs[c].failure);
  record.tables = {tables.combinations, tables.comparison};
  return record;
}

/// The text of compare.md: model, study and reference, both tables, the warnings.
std::string compareMarkdown(const CompareOptions& o, const Reference& reference, const ComparisonTables& tables,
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
  for (const auto& w : warnings) md << "- warning: " << w << "\n";
  return md.str();
}

}  // namespace

int runComparison(const Registry& registry, const CompareOptions& o, std::ostream& out, Progress& progress) {
  checkReferenceOptions(o);
  const StudySettings base = baseSettings(o.run);
  const std::vector<Combination> combos =
      combinations(o.axes, registry, [&base](const std::string& key) { return base.has(key) ? base.text(key, "") : ""; });
  const Reference reference = chooseReference(o, combos);
  checkCombinations(registry, o, combos);

  out << "Whirl compare: " << o.run.model_path << ", " << combos.size() << " combinations; reference: "
      << reference.description << "\n";
  std::vector<RunOutcome> runs = runAll(registry, o, combos, progress);

  ComparisonTables tables = compareRuns(o.axes, combos, runs, reference);
  if (!o.only.empty()) keepOnly(tables.comparison.rows, o.only);
  fs::create_directories(o.output_dir);
  const fs::path dir(o.output_dir);
  writeCsv(tables.comparison, (dir / "compare.csv").string());
  writeCsv(tables.combinations, (dir / "combinations.csv").string());
  const Results record = compareRecord(o, reference, tables, runs);
  writeJson(record, (dir / "compare.json").string());

  const std::string md = compareMarkdown(o, reference, tables, record.warnings);
  std::ofstream((dir / "compare.md").string()) << md;
  out << "\n" << md << "\nResults written to " << o.output_dir
      << "/ (compare.md, compare.csv, combinations.csv, compare.json; every run in runs/NN/)\n";
  return 0;
}

}  // namespace whirl::compare
