// libFuzzer target: the legacy deck reader and the converter (readDeckText, deckToWhirl).
// A bad deck is a whirl::Error. A deck the converter accepts must give model files that
// read back with readModelText and study files that read back with StudySettings::loadIni:
// a converted file that does not read is a finding (abort), like anything but a whirl::Error
// escaping the reader or the converter.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "FuzzSupport.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"
#include "whirl/io/StudySettings.hpp"
#include "whirl/io/deck/DeckReader.hpp"
#include "whirl/io/deck/DeckToWhirl.hpp"

namespace {

/// Known finding (docs/validation.md, "Fuzzing"): the deck reader accepts card values outside
/// the ranges the model reader declares (e.g. a Card 4 diameter of 3.1e-96 in), so the converted
/// model is refused with "...; valid: [lo, hi] unit". Each key is reported once on stderr and the
/// input is not saved, so that the fuzzer can look past it; WHIRL_FUZZ_SKIP_KNOWN=1 skips it (fixed: by default it aborts).
bool knownRangeGap(const std::string& message) {
  if (whirl::fuzz::keepKnown() || message.find("; valid: ") == std::string::npos) return false;
  static std::set<std::string> seen;
  std::string key;
  const auto open = message.find("key '");
  if (open != std::string::npos) {
    for (std::size_t i = open + 5; i < message.size() && message[i] != '\''; ++i) {
      if (message[i] == '[') {  // segment[23].outer_diameter -> segment[].outer_diameter
        key += "[]";
        while (i < message.size() && message[i] != ']') ++i;
      } else {
        key += message[i];
      }
    }
  }
  if (seen.insert(key).second)
    std::fprintf(stderr, "fuzz known finding (deck value outside the model range): %s\n", message.c_str());
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = whirl::fuzz::text(data, size);
  if (whirl::fuzz::knownDeckTextGap(input)) return 0;
  std::vector<whirl::deck::WhirlPart> parts;
  try {
    const whirl::deck::Deck deck = whirl::deck::readDeckText(input, "fuzz.deck");
    parts = whirl::deck::deckToWhirl(deck);
  } catch (const whirl::Error&) {
    return 0;
  }
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string part = "part " + std::to_string(k + 1);
    try {
      (void)whirl::readModelText(parts[k].model_toml, "converted.toml");
    } catch (const whirl::Error& e) {
      if (knownRangeGap(e.what())) continue;
      whirl::fuzz::finding(part + ": the converted model does not read back: " + e.what() +
                           "\n--- converted model ---\n" + parts[k].model_toml);
    }
    try {
      whirl::StudySettings study;
      study.loadIni(whirl::fuzz::scratchFile("converted.ini", parts[k].study_ini));
    } catch (const whirl::Error& e) {
      whirl::fuzz::finding(part + ": the converted study does not read back: " + e.what() +
                           "\n--- converted study ---\n" + parts[k].study_ini);
    }
  }
  return 0;
}
