#include "whirl/study/DeckRun.hpp"

#include <filesystem>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/io/deck/Convert.hpp"
#include "whirl/io/deck/DeckReader.hpp"
#include "whirl/io/deck/DeckToWhirl.hpp"
#include "whirl/io/deck/ReportLayout.hpp"
#include "whirl/io/deck/WhirlInput.hpp"
#include "whirl/io/deck/WhirlToDeck.hpp"
#include "whirl/study/RunToFolder.hpp"

namespace whirl::deck {

namespace fs = std::filesystem;

bool isReportLayout(const std::string& layout) {
  if (layout == "report") return true;
  if (layout == "whirl" || layout.empty()) return false;
  throw InputError("--layout '" + layout + "'; valid: whirl (Whirl's tables), report (the seed report's numbered items)");
}

namespace {

std::string joined(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (const auto& x : v) out += (out.empty() ? "" : sep) + x;
  return out;
}

/// The deck of a model file's study for the report layout: only the entries of analysis.run the
/// report's program can express. Each entry is tried alone; one that has no report item, or
/// exceeds the program's limits, is left out with the reason (`left_out`). InputError if none is
/// left, naming every reason.
Deck layoutDeck(const Registry& registry, const StudyOptions& options, std::vector<LoadedPart>& loaded,
                std::vector<std::string>& left_out) {
  const std::string model = options.model_path, study = studyOf(model, options.study_path);
  std::vector<std::string> entries;
  {
    LoadedPart probe;
    loadPart(probe, model, study, options.overrides);
    entries = probe.study.words("analysis.run", {"natural_frequencies"});
  }
  std::vector<std::string> kept, reasons;
  for (const auto& e : entries) {
    std::vector<std::string> overrides = options.overrides;
    overrides.push_back("analysis.run=" + e);
    try {
      std::vector<LoadedPart> one(1);
      loadPart(one[0], model, study, overrides);
      auto src = whirlSources(one, registry);
      whirlToDeck(src);
      kept.push_back(e);
    } catch (const InputError& err) {
      left_out.push_back(e);
      reasons.push_back(e + ": " + err.what());
    }
  }
  if (kept.empty())
    throw InputError("--layout report: no analysis of this study has an item in the report's printout (" +
                     joined(reasons, "; ") + ")");
  std::vector<std::string> overrides = options.overrides;
  overrides.push_back("analysis.run=" + joined(kept, ", "));
  loaded.resize(1);
  loadPart(loaded[0], model, study, overrides);
  auto src = whirlSources(loaded, registry);
  Deck deck = whirlToDeck(src);
  for (std::size_t i = 0; i < left_out.size(); ++i) left_out[i] = reasons[i];
  return deck;
}

}  // namespace

void runLegacy(const Registry& registry, const StudyOptions& options, bool deck_input, const std::string& layout,
               std::ostream& out, Progress& progress, std::ostream* notes) {
  const bool report = isReportLayout(layout);
  const fs::path dir = options.output_dir;
  std::vector<LoadedPart> loaded;
  std::vector<StudyOptions> runs;
  std::vector<std::vector<int>> part_groups;  // the deck's speed groups each part computes
  std::vector<std::string> left_out;           // analyses the report layout cannot print, with the reason
  Deck deck;
  if (deck_input) {
    if (!options.study_path.empty())
      throw InputError("-c " + options.study_path + ": a deck carries its own study (Cards 10-17); change it with "
                       "--set section.key=value, or convert it (whirl convert) and edit the study file");
    deck = readDeckFile(options.model_path);
    const auto parts = deckToWhirl(deck);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const fs::path pdir = parts.size() > 1 ? dir / ("part" + std::to_string(k + 1)) : dir;
      const fs::path stem = pdir / fs::path(options.model_path).stem();
      for (const char* ext : {".toml", ".ini"})  // rerunning into a folder replaces them, but never the deck
        checkOutputFile(stem.string() + ext, {options.model_path}, true);
      writeTextFile(stem.string() + ".toml", parts[k].model_toml);
      writeTextFile(stem.string() + ".ini", parts[k].study_ini);
      StudyOptions ro = options;
      ro.model_path = stem.string() + ".toml";
      ro.study_path = stem.string() + ".ini";
      ro.output_dir = pdir.string();
      runs.push_back(ro);
      part_groups.push_back(parts[k].groups);
    }
    out << "Deck " << options.model_path << " (" << deck.ncase << " speed group" << (deck.ncase > 1 ? "s" : "")
        << ") converted to " << parts.size() << " Whirl model" << (parts.size() > 1 ? "s" : "") << " in " << dir.string()
        << "/\n";
  } else {
    runs.push_back(options);
    const fs::path model = options.model_path;
    if (report) {
      deck = layoutDeck(registry, options, loaded, left_out);
    } else {
      loaded.resize(1);
      loadPart(loaded[0], model.string(), studyOf(model.string(), options.study_path), options.overrides);
      auto src = whirlSources(loaded, registry);
      deck = whirlToDeck(src);
    }
    if (runs[0].study_path.empty()) runs[0].study_path = studyOf(model.string(), "");
    part_groups.emplace_back();
    for (int g = 1; g <= int(deck.groups.size()); ++g) part_groups.back().push_back(g);
  }
  std::vector<Results> records;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (!report) {
      if (runs.size() > 1) out << "\n=== Part " << k + 1 << " of " << runs.size() << " (" << runs[k].model_path << ")\n";
      records.push_back(runToFolder(registry, runs[k], out, progress, notes));
      continue;
    }
    std::ostringstream whirl_report;  // Whirl's own printout goes to a file beside the results
    records.push_back(runToFolder(registry, runs[k], whirl_report, progress, notes));
    writeTextFile((fs::path(runs[k].output_dir) / "whirl-report.txt").string(), whirl_report.str());
  }
  if (!left_out.empty())
    out << "note: --layout report prints the analyses the report's program has items for; left out (their results "
           "are in whirl-report.txt and the CSV files): "
        << joined(left_out, "; ") << "\n";
  if (report) printReportLayout(deck, records, part_groups, out);
}

}  // namespace whirl::deck
