#include "DeckCommands.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <boost/program_options.hpp>

#include "DeckReader.hpp"
#include "DeckToWhirl.hpp"
#include "DeckWriter.hpp"
#include "ReportLayout.hpp"
#include "WhirlInput.hpp"
#include "WhirlToDeck.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"

namespace whirl::deck {

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

void writeFile(const fs::path& p, const std::string& text) {
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  std::ofstream out(p);
  if (!out) throw InputError(p.string() + ": cannot write");
  out << text;
}

/// The files of part k (1-based) of a conversion to `model`: MODEL.toml/.ini, MODEL-2.toml/.ini, ...
std::pair<fs::path, fs::path> partFiles(const fs::path& model, std::size_t k, std::size_t parts) {
  fs::path m = model;
  if (parts > 1 && k > 1) m = model.parent_path() / (model.stem().string() + "-" + std::to_string(k) + ".toml");
  fs::path s = m;
  s.replace_extension(".ini");
  return {m, s};
}

/// The study of a model given on the command line: -c, else MODEL.ini, else study.ini beside it.
fs::path studyOf(const fs::path& model, const std::string& given) {
  if (!given.empty()) return given;
  fs::path same = model;
  same.replace_extension(".ini");
  if (fs::exists(same)) return same;
  return model.parent_path() / "study.ini";
}

}  // namespace

bool isReportLayout(const std::string& layout) {
  if (layout == "report") return true;
  if (layout == "whirl" || layout.empty()) return false;
  throw InputError("--layout '" + layout + "'; valid: whirl (Whirl's tables), report (the seed report's numbered items)");
}

void runLegacy(const Registry& registry, const app::RunOptions& options, bool deck_input, const std::string& layout,
               std::ostream& out) {
  const bool report = isReportLayout(layout);
  const fs::path dir = options.output_dir;
  std::vector<LoadedPart> loaded;
  std::vector<app::RunOptions> runs;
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
      writeFile(stem.string() + ".toml", parts[k].model_toml);
      writeFile(stem.string() + ".ini", parts[k].study_ini);
      app::RunOptions ro = options;
      ro.model_path = stem.string() + ".toml";
      ro.study_path = stem.string() + ".ini";
      ro.output_dir = pdir.string();
      runs.push_back(ro);
      part_groups.push_back(parts[k].groups);
    }
    out << "Deck " << options.model_path << " (" << deck.ncase << " speed group" << (deck.ncase > 1 ? "s" : "")
        << ") converted to " << parts.size()
        << " Whirl model" << (parts.size() > 1 ? "s" : "") << " in " << dir.string() << "/\n";
  } else {
    runs.push_back(options);
    loaded.resize(1);
    const fs::path model = options.model_path;
    loadPart(loaded[0], model.string(), studyOf(model, options.study_path).string(), options.overrides);
    auto src = whirlSources(loaded, registry);
    deck = whirlToDeck(src);
    if (runs[0].study_path.empty()) runs[0].study_path = studyOf(model, "").string();
    part_groups.emplace_back();
    for (int g = 1; g <= int(deck.groups.size()); ++g) part_groups.back().push_back(g);
  }
  std::vector<app::RunRecord> records;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (!report) {
      if (runs.size() > 1) out << "\n=== Part " << k + 1 << " of " << runs.size() << " (" << runs[k].model_path << ")\n";
      records.push_back(app::runStudy(registry, runs[k], out));
      continue;
    }
    std::ostringstream whirl_report;  // Whirl's own printout goes to a file beside the results
    records.push_back(app::runStudy(registry, runs[k], whirl_report));
    writeFile(fs::path(runs[k].output_dir) / "whirl-report.txt", whirl_report.str());
  }
  if (report) printReportLayout(deck, records, part_groups, out);
}

int convertCommand(const std::vector<std::string>& args, const Registry& registry, std::ostream& out) {
  po::options_description opts("whirl convert");
  opts.add_options()("input", po::value<std::vector<std::string>>()->composing(), "deck, or model files")(
      "output,o", po::value<std::string>(), "output file")("to", po::value<std::string>(), "deck or whirl")(
      "study,c", po::value<std::string>(), "study of a single model")(
      "set", po::value<std::vector<std::string>>()->composing(), "study override");
  po::positional_options_description pos;
  pos.add("input", -1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(std::string("whirl convert: ") + e.what());
  }
  if (!vm.count("input"))
    throw InputError("whirl convert needs an input: whirl convert DECK -o MODEL.toml | whirl convert MODEL.toml... --to deck -o OUT.deck");
  const auto inputs = vm["input"].as<std::vector<std::string>>();
  const bool from_deck = looksLikeDeck(inputs.front());
  const std::string to = vm.count("to") ? vm["to"].as<std::string>() : (from_deck ? "whirl" : "deck");
  if (to != "whirl" && to != "deck") throw InputError("whirl convert --to '" + to + "'; valid: deck, whirl");
  if (to == "whirl") {
    if (!from_deck || inputs.size() != 1)
      throw InputError("whirl convert --to whirl needs one deck (a .deck file or a file whose first line is Card 1)");
    const Deck d = readDeckFile(inputs.front());
    const auto parts = deckToWhirl(d);
    fs::path model = vm.count("output") ? fs::path(vm["output"].as<std::string>())
                                        : fs::path(inputs.front()).replace_extension(".toml");
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const auto [m, s] = partFiles(model, k + 1, parts.size());
      writeFile(m, parts[k].model_toml);
      writeFile(s, parts[k].study_ini);
      out << "wrote " << m.string() << " and " << s.string() << " (speed groups";
      for (int g : parts[k].groups) out << " " << g;
      out << ")\n";
    }
    if (parts.size() > 1)
      out << "(the speed groups have different bearing data, and a Whirl model has one set of bearings: run each part, "
             "or run the deck itself with 'whirl run " << inputs.front() << "')\n";
    return 0;
  }
  if (from_deck) throw InputError("whirl convert --to deck needs Whirl model files, not a deck ('" + inputs.front() + "')");
  if (vm.count("study") && inputs.size() > 1)
    throw InputError("whirl convert: -c applies to one model; with several, each uses MODEL.ini beside it");
  std::vector<LoadedPart> loaded(inputs.size());
  const auto overrides = vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};
  for (std::size_t k = 0; k < inputs.size(); ++k)
    loadPart(loaded[k], inputs[k], studyOf(inputs[k], vm.count("study") ? vm["study"].as<std::string>() : "").string(), overrides);
  auto src = whirlSources(loaded, registry);
  const std::string text = writeDeck(whirlToDeck(src));
  readDeckText(text, "(written deck)");  // what we write must read back
  if (vm.count("output")) {
    writeFile(vm["output"].as<std::string>(), text);
    out << "wrote " << vm["output"].as<std::string>() << "\n";
  } else {
    out << text;
  }
  return 0;
}

}  // namespace whirl::deck
