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

}  // namespace

int runComparison(const Registry& registry, const CompareOptions& o, std::ostream& out, Progress& progress) {
  for (const auto& r : o.reference)
    if (r.find('=') == std::string::npos) throw InputError("--reference '" + r + "': expected section.key=value");
  if (!o.exact_file.empty() && !o.reference.empty())
    throw InputError("whirl compare: give either --reference or --exact, not both");
  const StudySettings base = baseSettings(o.run);
  const std::vector<Combination> combos =
      combinations(o.axes, registry, [&base](const std::string& key) { return base.has(key) ? base.text(key, "") : ""; });

  Reference reference;
  if (!o.exact_file.empty()) {
    reference.exact = readExactValues(o.exact_file);
    reference.description = "exact values from " + o.exact_file;
  } else {
    reference.combination = o.reference.empty() ? int(combos.size()) - 1 : namedReference(combos, o.reference);
    const std::string label = combos[std::size_t(reference.combination)].label();
    reference.description = (o.reference.empty() ? "the most refined combination: " : "combination: ") + label;
  }

  // every combination is read and checked before anything runs
  for (std::size_t c = 0; c < combos.size(); ++c) {
    try {
      const Study check(registry, optionsFor(o, combos[c], c));
    } catch (const InputError& e) {
      throw InputError("combination " + std::to_string(c + 1) + " of " + std::to_string(combos.size()) + " (" +
                       combos[c].label() + "): " + e.what());
    }
  }

  out << "Whirl compare: " << o.run.model_path << ", " << combos.size() << " combinations; reference: "
      << reference.description << "\n";
  std::vector<RunOutcome> runs(combos.size());
  {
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
  }

  ComparisonTables tables = compareRuns(o.axes, combos, runs, reference);
  if (!o.only.empty()) {
    auto& rows = tables.comparison.rows;
    rows.erase(std::remove_if(rows.begin(), rows.end(),
                              [&o](const std::vector<Cell>& row) {
                                const std::string& id = std::get<std::string>(row.front());
                                return std::none_of(o.only.begin(), o.only.end(), [&id](const std::string& text) {
                                  return id.find(text) != std::string::npos;
                                });
                              }),
               rows.end());
    if (rows.empty()) throw InputError("--only: no quantity id contains the given text; see an unfiltered compare.csv");
  }
  fs::create_directories(o.output_dir);
  const fs::path dir(o.output_dir);
  writeCsv(tables.comparison, (dir / "compare.csv").string());
  writeCsv(tables.combinations, (dir / "combinations.csv").string());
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
  writeJson(record, (dir / "compare.json").string());

  std::ostringstream md;
  md << "Model `" << o.run.model_path << "`";
  if (!o.run.study_path.empty()) md << ", study `" << o.run.study_path << "`";
  md << "; reference: " << reference.description << ".\n\n";
  for (const auto& t : {tables.combinations, tables.comparison}) {
    md << "**" << t.title << "**\n\n";
    writeMarkdown(t, md);
    md << "\n";
  }
  for (const auto& w : record.warnings) md << "- warning: " << w << "\n";
  std::ofstream((dir / "compare.md").string()) << md.str();
  out << "\n" << md.str() << "\nResults written to " << o.output_dir
      << "/ (compare.md, compare.csv, combinations.csv, compare.json; every run in runs/NN/)\n";
  return 0;
}

}  // namespace whirl::compare
