#include "whirl/io/deck/Convert.hpp"

#include <filesystem>
#include <fstream>

#include "whirl/core/Error.hpp"
#include "whirl/io/deck/DeckReader.hpp"
#include "whirl/io/deck/DeckToWhirl.hpp"
#include "whirl/io/deck/DeckWriter.hpp"
#include "whirl/io/deck/WhirlInput.hpp"
#include "whirl/io/deck/WhirlToDeck.hpp"

namespace whirl::deck {

namespace fs = std::filesystem;

void writeTextFile(const std::string& path, const std::string& text) {
  const fs::path p = path;
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  std::ofstream out(p);
  if (!out) throw InputError(p.string() + ": cannot write");
  out << text;
}

std::string studyOf(const std::string& model, const std::string& given) {
  if (!given.empty()) return given;
  fs::path same = model;
  same.replace_extension(".ini");
  if (fs::exists(same)) return same.string();
  return (fs::path(model).parent_path() / "study.ini").string();
}

std::vector<ConvertedPart> convertDeck(const std::string& deck, const std::string& model) {
  const Deck d = readDeckFile(deck);
  const auto parts = deckToWhirl(d);
  std::vector<ConvertedPart> out;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    fs::path m = model;  // MODEL.toml/.ini, MODEL-2.toml/.ini, ...
    if (parts.size() > 1 && k > 0) m = m.parent_path() / (m.stem().string() + "-" + std::to_string(k + 1) + ".toml");
    fs::path s = m;
    s.replace_extension(".ini");
    writeTextFile(m.string(), parts[k].model_toml);
    writeTextFile(s.string(), parts[k].study_ini);
    out.push_back({m.string(), s.string(), parts[k].groups});
  }
  return out;
}

std::string convertToDeck(const std::vector<std::string>& models, const std::string& study,
                          const std::vector<std::string>& overrides, const Registry& registry) {
  if (!study.empty() && models.size() > 1)
    throw InputError("whirl convert: -c applies to one model; with several, each uses MODEL.ini beside it");
  std::vector<LoadedPart> loaded(models.size());
  for (std::size_t k = 0; k < models.size(); ++k) loadPart(loaded[k], models[k], studyOf(models[k], study), overrides);
  auto src = whirlSources(loaded, registry);
  const std::string text = writeDeck(whirlToDeck(src));
  readDeckText(text, "(written deck)");  // what we write must read back
  return text;
}

}  // namespace whirl::deck
