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

void runLegacy(const Registry& registry, const StudyOptions& options, bool deck_input, const std::string& layout,
               std::ostream& out, Progress& progress) {
  const bool report = isReportLayout(layout);
  const fs::path dir = options.output_dir;
  std::vector<LoadedPart> loaded;
  std::vector<StudyOptions> runs;
  std::vector<std::vector<int>> part_groups;  // the deck's speed groups each part computes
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
    loaded.resize(1);
    const fs::path model = options.model_path;
    loadPart(loaded[0], model.string(), studyOf(model.string(), options.study_path), options.overrides);
    auto src = whirlSources(loaded, registry);
    deck = whirlToDeck(src);
    if (runs[0].study_path.empty()) runs[0].study_path = studyOf(model.string(), "");
    part_groups.emplace_back();
    for (int g = 1; g <= int(deck.groups.size()); ++g) part_groups.back().push_back(g);
  }
  std::vector<Results> records;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (!report) {
      if (runs.size() > 1) out << "\n=== Part " << k + 1 << " of " << runs.size() << " (" << runs[k].model_path << ")\n";
      records.push_back(runToFolder(registry, runs[k], out, progress));
      continue;
    }
    std::ostringstream whirl_report;  // Whirl's own printout goes to a file beside the results
    records.push_back(runToFolder(registry, runs[k], whirl_report, progress));
    writeTextFile((fs::path(runs[k].output_dir) / "whirl-report.txt").string(), whirl_report.str());
  }
  if (report) printReportLayout(deck, records, part_groups, out);
}

}  // namespace whirl::deck
