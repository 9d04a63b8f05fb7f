#pragma once
/// @file Convert.hpp
/// `whirl convert`: a deck of the seed report -> Whirl model and study files (one pair per
/// part: speed groups with different bearing data), and Whirl models with their studies -> a deck.
#include <string>
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl::deck {

/// A part written by convertDeck: its model and study files and the deck's speed groups in it.
struct ConvertedPart {
  std::string model, study;
  std::vector<int> groups;
};

/// Converts deck file `deck` into MODEL.toml + MODEL.ini (parts after the first:
/// MODEL-2.toml, ...). InputError naming file, line and card for a bad deck; InputError
/// (checkOutputFile) before anything is written if a file to write is the deck itself, or
/// exists and `force` is false.
WHIRL_API std::vector<ConvertedPart> convertDeck(const std::string& deck, const std::string& model, bool force = false);

/// InputError if `output` exists and is one of `inputs` (the same file, by
/// std::filesystem::equivalent: also through links), or is an existing regular file and `force`
/// is false (a device such as /dev/stdout is written into, not overwritten).
WHIRL_API void checkOutputFile(const std::string& output, const std::vector<std::string>& inputs, bool force);

/// The deck of Whirl models (each with its study: `study` for a single model, else MODEL.ini
/// or study.ini beside it), checked to read back.
WHIRL_API std::string convertToDeck(const std::vector<std::string>& models, const std::string& study,
                                    const std::vector<std::string>& overrides, const Registry& registry);

/// The study of a model given on the command line: `given`, else MODEL.ini, else study.ini beside it.
WHIRL_API std::string studyOf(const std::string& model, const std::string& given);

/// Writes `text` into `path` (creating its folder; writeFileAtomically()); Error if it cannot.
WHIRL_API void writeTextFile(const std::string& path, const std::string& text);

}  // namespace whirl::deck
