#include "whirl/io/deck/Convert.hpp"

#include <filesystem>

#include "whirl/core/Error.hpp"
#include "whirl/core/Files.hpp"
#include "whirl/io/deck/DeckReader.hpp"
#include "whirl/io/deck/DeckToWhirl.hpp"
#include "whirl/io/deck/DeckWriter.hpp"
#include "whirl/io/deck/WhirlInput.hpp"
#include "whirl/io/deck/WhirlToDeck.hpp"

namespace whirl::deck {

namespace fs = std::filesystem;

void writeTextFile(const std::string& path, const std::string& text) {
  const fs::path p = path;
  if (p.has_parent_path()) createFolder(p.parent_path().string());
  writeFileAtomically(path, text);
}

std::string studyOf(const std::string& model, const std::string& given) {
  if (!given.empty()) return given;
  fs::path same = model;
  same.replace_extension(".ini");
  if (fs::exists(same)) return same.string();
  return (fs::path(model).parent_path() / "study.ini").string();
}

void checkOutputFile(const std::string& output, const std::vector<std::string>& inputs, bool force) {
  std::error_code ec;
  if (!fs::exists(output, ec)) return;
  for (const auto& in : inputs)
    if (fs::equivalent(output, in, ec))
      throw InputError(output + ": is the input file " + in + "; Whirl never writes over an input file (give another -o)");
  // a device or pipe (/dev/stdout, /dev/null) is written into, not overwritten
  if (!force && fs::is_regular_file(output, ec))
    throw InputError(output + ": exists; whirl convert overwrites a file only with --force (or give another -o)");
}

std::vector<ConvertedPart> convertDeck(const std::string& deck, const std::string& model, bool force) {
  const Deck d = readDeckFile(deck);
  const auto parts = deckToWhirl(d);
  std::vector<ConvertedPart> out;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    fs::path m = model;  // MODEL.toml/.ini, MODEL-2.toml/.ini, ...
    if (parts.size() > 1 && k > 0) m = m.parent_path() / (m.stem().string() + "-" + std::to_string(k + 1) + ".toml");
    fs::path s = m;
    s.replace_extension(".ini");
    if (s == m) throw InputError("-o " + model + ": the study is written to MODEL.ini; give the model file another extension (.toml)");
    out.push_back({m.string(), s.string(), parts[k].groups});
  }
  for (const auto& p : out) {  // nothing is written unless every file may be
    checkOutputFile(p.model, {deck}, force);
    checkOutputFile(p.study, {deck}, force);
  }
  for (std::size_t k = 0; k < parts.size(); ++k) {
    writeTextFile(out[k].model, parts[k].model_toml);
    writeTextFile(out[k].study, parts[k].study_ini);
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
